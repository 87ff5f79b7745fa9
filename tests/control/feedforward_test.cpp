// The failure study's feed-forward torques against their definitions: gravity compensation
// holds the arm against its weight, the velocity term is C(q, u) of the Christoffel test
// (dynamics_terms_test.cpp checks calcCoriolisTorque = −C and calcGravityTorque = −∇V), and
// the computed torque is the inverse dynamics M a + C − g, with M from Simbody's calcM.
#include "control/feedforward.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/joint_torques.h"
#include "control/trial.h"
#include "control/world.h"

namespace causact {
namespace {

using namespace SimTK;

/// No object, no contact surfaces, no stops: only the body's own dynamics.
WorldParameters freeWorld() {
  WorldParameters p;
  p.body.contact = false;
  p.body.stops = false;
  return p;
}

/// A world whose PID has zero gains (no feedback effort) and the feed-forward `kind`.
struct FeedforwardWorld {
  explicit FeedforwardWorld(FeedforwardKind kind) {
    PidGains none;
    none.kp = none.ki = none.kd = {0, 0, 0};
    none.setPointOmega = 8.0;
    world = std::make_unique<World>(
        freeWorld(), nullptr, TablePlacement{0.35, 0.0},
        [&](MultibodySystem& system, GeneralForceSubsystem& forces, const ArmHand& body) {
          pid = new PidController(system.getMatterSubsystem(), body, none,
                                  makeFeedforward(kind, system.getMatterSubsystem(), gravity, body, pid));
          Force::Custom(forces, pid);
        });
    gravity = world->gravity();
  }
  std::unique_ptr<World> world;
  PidController* pid = nullptr;
  const Force::Gravity* gravity = nullptr;
};

/// Arm posture and every rate drawn at random (arm angles inside their ranges, rates in
/// ±1.5 rad/s), realized to Stage::Velocity.
State randomState(const World& world, std::mt19937& rng) {
  State s = world.restState();
  std::uniform_real_distribution<double> unit(-1.0, 1.0), frac(0.0, 1.0);
  ArmAngles q;
  for (int j = 0; j < 3; ++j) {
    const JointRange& r = world.body().arm().range[j];
    q[j] = r.low + frac(rng) * (r.high - r.low);
  }
  world.body().setArmAngles(s, q);
  for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = 1.5 * unit(rng);
  world.system().realize(s, Stage::Velocity);
  return s;
}

ArmAngles armDrift(FeedforwardKind kind, double seconds) {
  FeedforwardWorld f(kind);
  State s = f.world->restState();
  const ArmAngles raised{0.3, 0.9, 1.4};
  f.world->body().setArmAngles(s, raised);
  f.pid->jumpToGoal(s, raised);
  RungeKuttaMersonIntegrator integ(f.world->system());
  integ.setAccuracy(1e-6);
  TimeStepper stepper(f.world->system(), integ);
  stepper.initialize(s);
  stepper.stepTo(seconds);
  const ArmAngles q = f.world->body().armAngles(integ.getState());
  return {q[0] - raised[0], q[1] - raised[1], q[2] - raised[2]};
}

double norm(const ArmAngles& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

TEST(Feedforward, NamesRoundTrip) {
  for (FeedforwardKind k : kFeedforwardKinds) EXPECT_EQ(parseFeedforwardKind(toString(k)), k);
  EXPECT_FALSE(parseFeedforwardKind("coriolis").has_value());
}

// With no PID effort the arm falls from a raised posture; the gravity feed-forward holds it
// (what moves it then is only the passive hand settling under its own weight).
TEST(Feedforward, GravityFeedforwardHoldsTheArmWithoutPidEffort) {
  const double falls = norm(armDrift(FeedforwardKind::None, 0.4));
  const double held = norm(armDrift(FeedforwardKind::Gravity, 0.4));
  EXPECT_GT(falls, 0.3) << "the arm must fall without effort, or the test shows nothing";
  EXPECT_LT(held, 0.02 * falls);
}

TEST(Feedforward, GravityAndVelocityTermsCancelWhatTheBodyExerts) {
  std::mt19937 rng(11);
  for (FeedforwardKind kind :
       {FeedforwardKind::Gravity, FeedforwardKind::Velocity, FeedforwardKind::GravityVelocity}) {
    FeedforwardWorld f(kind);
    const World& w = *f.world;
    for (int trial = 0; trial < 20; ++trial) {
      const State s = randomState(w, rng);
      const ArmAngles g = calcGravityTorque(w.matter(), w.gravity(), w.body(), s);
      const ArmAngles c = calcCoriolisTorque(w.matter(), w.body(), s);  // −C
      const ArmAngles tau = f.pid->calcTorque(s);  // zero gains: the feed-forward alone
      for (int j = 0; j < 3; ++j) {
        const double want = (kind != FeedforwardKind::Velocity ? -g[j] : 0.0) +
                            (kind != FeedforwardKind::Gravity ? -c[j] : 0.0);
        if (std::abs(want) < 0.99 * f.pid->gains().torqueLimit[j]) {  // not saturated
          EXPECT_NEAR(tau[j], want, 1e-9 * (1 + std::abs(want))) << toString(kind) << " j" << j;
        }
      }
    }
  }
}

// C(q, u) is a quadratic form in u: zero at rest, four times as large at twice the rates.
TEST(Feedforward, VelocityTermIsQuadraticInTheRates) {
  FeedforwardWorld f(FeedforwardKind::Velocity);
  const World& w = *f.world;
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    State s = randomState(w, rng);
    const ArmAngles c1 = calcCoriolisTorque(w.matter(), w.body(), s);
    s.updU() *= 2.0;
    w.system().realize(s, Stage::Velocity);
    const ArmAngles c2 = calcCoriolisTorque(w.matter(), w.body(), s);
    s.updU() = 0.0;
    w.system().realize(s, Stage::Velocity);
    const ArmAngles c0 = calcCoriolisTorque(w.matter(), w.body(), s);
    double scale = 0;
    for (int j = 0; j < 3; ++j) scale = std::max(scale, std::abs(c1[j]));
    ASSERT_GT(scale, 1e-3) << "rates too small to show the term";
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(c2[j], 4.0 * c1[j], 1e-9 * scale) << j;
      EXPECT_NEAR(c0[j], 0.0, 1e-12) << j;
    }
  }
}

// calcComputedTorque(a) = [M (a, 0)]_arm + C − g, with M from calcM and C, g from the tested
// torque terms: at 20 random states and arm accelerations.
TEST(Feedforward, ComputedTorqueIsTheInverseDynamicsOfTheArmAcceleration) {
  FeedforwardWorld f(FeedforwardKind::ComputedTorque);
  const World& w = *f.world;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> acc(-20.0, 20.0);
  for (int trial = 0; trial < 20; ++trial) {
    const State s = randomState(w, rng);
    const ArmAngles a{acc(rng), acc(rng), acc(rng)};
    Matrix M;
    w.matter().calcM(s, M);
    const auto ux = w.body().armUIndices(s);
    const ArmAngles g = calcGravityTorque(w.matter(), w.gravity(), w.body(), s);
    const ArmAngles c = calcCoriolisTorque(w.matter(), w.body(), s);
    const ArmAngles tau = calcComputedTorque(w.matter(), w.gravity(), w.body(), s, a);
    for (int i = 0; i < 3; ++i) {
      double Ma = 0;
      for (int k = 0; k < 3; ++k) Ma += M(ux[i], ux[k]) * a[k];
      const double want = Ma - c[i] - g[i];
      EXPECT_NEAR(tau[i], want, 1e-9 * (1 + std::abs(want))) << "joint " << i;
    }
  }
}

/// The largest |s − q| over a free reach's samples [rad].
double maxTrackingError(FeedforwardKind kind) {
  TrialSpec spec;
  spec.object = "none";
  spec.world = freeWorld();
  spec.schedule.goal = {0.2, 1.2, 1.3};
  spec.duration = 1.0;
  spec.feedforward = kind;
  const TrialRecord r = runTrial(spec);
  double worst = 0;
  for (const TrialSample& x : r.samples)
    for (int j = 0; j < 3; ++j) worst = std::max(worst, std::abs(x.setPoint[j] - x.q[j]));
  return worst;
}

// Computed-torque tracking follows the filtered set-point far more closely than the plain PID.
TEST(Feedforward, ComputedTorqueTracksTheSetPointCloserThanThePlainPid) {
  const double plain = maxTrackingError(FeedforwardKind::None);
  const double tracked = maxTrackingError(FeedforwardKind::ComputedTorque);
  EXPECT_GT(plain, 0.05) << "the plain PID must lag, or the test shows nothing";
  EXPECT_LT(tracked, 0.3 * plain);
}

}  // namespace
}  // namespace causact
