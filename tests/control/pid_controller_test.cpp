// The PID loop against analytic references: a single-joint step response,
// the proportional-only steady error under gravity and its removal by the
// integral, and conditional-integration anti-windup under saturation.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "biomech/arm_kinematics.h"
#include "control/joint_torques.h"
#include "control/loop_integrator.h"
#include "control/pid_controller.h"
#include "control/world.h"

namespace causact {
namespace {

using namespace SimTK;

/// World without an object and with a PidController installed.
struct PidWorld {
  PidController* pid = nullptr;  // owned by its Force::Custom
  std::unique_ptr<World> world;

  PidWorld(const WorldParameters& params, const PidGains& gains) {
    world = std::make_unique<World>(params, nullptr, TablePlacement{0.35, 0.0},
                                    [&](MultibodySystem& system, GeneralForceSubsystem& forces,
                                        const ArmHand& body) {
                                      pid = new PidController(system.getMatterSubsystem(), body, gains);
                                      Force::Custom(forces, pid);
                                    });
  }
};

/// Every mobilizer except the elbow locked in place.
void lockAllButElbow(const ArmHand& body, State& s) {
  body.upperArm().lock(s);
  body.palm().lock(s);
  for (std::size_t d = 0; d < body.hand().digits.size(); ++d) {
    body.proximal(d).lock(s);
    body.distal(d).lock(s);
  }
}

/// Analytic step response of I θ'' + c θ' + k θ = k θg from rest at θ0.
/// Requires the underdamped case (ζ < 1).
double stepResponse(double I, double c, double k, double theta0, double thetaG, double t) {
  const double wn = std::sqrt(k / I), zeta = c / (2 * std::sqrt(k * I));
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  const double e0 = theta0 - thetaG;
  return thetaG + e0 * std::exp(-zeta * wn * t) *
                      (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
}

void singleJointStep(IntegratorKind kind) {
  WorldParameters params;
  params.gravity = false;
  params.body.contact = false;
  PidGains gains;
  gains.setPointOmega = 0;  // the PID law itself: it tracks the goal
  gains.ki = {0, 0, 0};
  gains.kp[2] = 20.0;
  gains.kd[2] = 0.8;  // underdamped, so the test sees frequency and decay
  PidWorld pw(params, gains);
  const World& world = *pw.world;
  const ArmHand& body = world.body();

  State s = world.restState();
  const ArmAngles q0{0.2, 0.3, 1.0};
  const double step = 0.1;
  const ArmAngles goal{q0[0], q0[1], q0[2] + step};
  body.setArmAngles(s, q0);
  lockAllButElbow(body, s);
  pw.pid->setGoal(s, goal);
  world.system().realize(s, Stage::Acceleration);

  Matrix M;
  world.matter().calcM(s, M);
  const int e = body.armUIndices(s)[2];
  const double I = M(e, e);
  const double c = gains.kd[2] + body.arm().jointDamping;
  const double k = gains.kp[2];
  ASSERT_LT(c / (2 * std::sqrt(k * I)), 0.9);
  ASSERT_LT(k * step, gains.torqueLimit[2]);  // never saturates

  IntegratorSettings settings;
  settings.kind = kind;
  settings.accuracy = 1e-8;
  auto integ = makeLoopIntegrator(world.system(), settings, nullptr);
  integ->initialize(s);
  const Vector lockedQ = s.getQ();
  double maxErr = 0, maxDev = 0;
  for (int i = 1; i <= 500; ++i) {
    const double t = 0.002 * i;
    ASSERT_EQ(integ->advanceTo(t).kind, AdvanceResult::ReachedTime);
    const State& si = integ->state();
    ASSERT_NEAR(si.getTime(), t, 1e-12);
    const double theta = body.forearm().getOneQ(si, 0);
    maxErr = std::max(maxErr, std::abs(theta - stepResponse(I, c, k, q0[2], goal[2], t)));
    maxDev = std::max(maxDev, std::abs(theta - q0[2]));
    // the other mobilizers stay locked
    for (int qi = 0; qi < si.getNQ(); ++qi)
      if (qi != body.forearm().getFirstQIndex(si)) {
        ASSERT_NEAR(si.getQ()[qi], lockedQ[qi], 1e-12);
      }
    // the torque is the PD law (no integral, no saturation)
    const double tau = pw.pid->calcTorque(si)[2];
    ASSERT_NEAR(tau, k * (goal[2] - theta) - gains.kd[2] * body.forearm().getOneU(si, 0), 1e-12);
  }
  EXPECT_GT(maxDev, 1.05 * step);  // it really moved, and overshot
  // Integration tolerance 1e-8 (rel) / 1e-10 (abs): error a few 1e-7 rad at most.
  EXPECT_LT(maxErr, 1e-5 * step) << toString(kind);
}

TEST(PidController, SingleJointStepMatchesSecondOrderResponseCvode) {
  singleJointStep(IntegratorKind::Cvode);
}

TEST(PidController, SingleJointStepMatchesSecondOrderResponseCPodes) {
  singleJointStep(IntegratorKind::CPodes);
}

/// Runs the free arm (gravity on, contact off) from `goal` at rest for
/// `duration` and returns the final state.
State holdUnderGravity(PidWorld& pw, const ArmAngles& goal, double duration) {
  const World& world = *pw.world;
  State s = world.restState();
  world.body().setArmAngles(s, goal);
  pw.pid->setGoal(s, goal);
  world.system().realize(s, Stage::Acceleration);
  IntegratorSettings settings;
  settings.accuracy = 1e-7;
  auto integ = makeLoopIntegrator(world.system(), settings, nullptr);
  integ->initialize(s);
  EXPECT_EQ(integ->advanceTo(duration).kind, AdvanceResult::ReachedTime);
  State out = integ->state();
  world.system().realize(out, Stage::Acceleration);
  return out;
}

ArmAngles freeSpaceGoal(const WorldParameters& params) {
  // palm centre 0.25 m above the table, in front of the shoulder
  const auto q = solvePalmCentre(params.arm, params.hand, {0.30, 0.05, 0.25});
  if (!q) throw std::runtime_error("free-space goal out of reach");
  return *q;
}

TEST(PidController, ProportionalOnlySteadyErrorIsGravityTorqueOverKp) {
  WorldParameters params;
  params.body.contact = false;
  PidGains gains;
  gains.setPointOmega = 0;  // the PID law itself: it tracks the goal
  gains.ki = {0, 0, 0};
  PidWorld pw(params, gains);
  const ArmAngles goal = freeSpaceGoal(params);
  const State s = holdUnderGravity(pw, goal, 3.0);
  const World& world = *pw.world;
  const ArmAngles q = world.body().armAngles(s);
  const ArmAngles tg = calcGravityTorque(world.matter(), world.gravity(), world.body(), s);
  // At rest: kp (g − q) + τ_g = 0 on each arm joint (no arm springs, inside the
  // stops, hand forces act on hand mobilities only).
  for (int j = 0; j < 3; ++j) {
    const double err = goal[j] - q[j];
    const double expected = -tg[j] / gains.kp[j];
    EXPECT_NEAR(err, expected, 0.02 * std::abs(expected) + 1e-4) << "joint " << j;
  }
  // gravity pulls the arm down: pitch and elbow sag (q pitch above goal, elbow below)
  EXPECT_GT(q[1] - goal[1], 0.01);
  EXPECT_LT(q[2] - goal[2], -0.01);
}

TEST(PidController, IntegralRemovesSteadyErrorUnderGravity) {
  WorldParameters params;
  params.body.contact = false;
  PidWorld pw(params, PidGains{});
  const ArmAngles goal = freeSpaceGoal(params);
  const State s = holdUnderGravity(pw, goal, 3.0);
  const ArmAngles q = pw.world->body().armAngles(s);
  for (int j = 0; j < 3; ++j) EXPECT_LT(std::abs(goal[j] - q[j]), 1e-3) << "joint " << j;
  // and the integral holds the gravity torque: ki z ≈ −τ_g
  const ArmAngles z = pw.pid->getIntegral(s);
  const ArmAngles tg = calcGravityTorque(pw.world->matter(), pw.world->gravity(), pw.world->body(), s);
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(PidGains{}.ki[j] * z[j], -tg[j], 0.05 * std::abs(tg[j]) + 0.05) << "joint " << j;
}

TEST(PidController, NoWindupWhileSaturatedOutsideTheIntegralBand) {
  WorldParameters params;
  params.body.contact = false;
  PidGains gains;
  gains.setPointOmega = 0;  // the PID law itself: it tracks the goal
  PidWorld pw(params, gains);
  const World& world = *pw.world;
  const ArmHand& body = world.body();
  State s = world.restState();
  // Far from rest (−0.95, 0.55, 2.20): every joint starts saturated. The goal
  // lowers the arm so that gravity helps the pitch joint into the band (a goal
  // that must be held against a gravity torque above kp·integralBand is never
  // reached from below: see the report, and
  // IntegralNeverEngagesWhenGravitySagExceedsTheBand).
  const ArmAngles goal{1.2, 1.3, 0.3};
  pw.pid->setGoal(s, goal);
  world.system().realize(s, Stage::Acceleration);
  IntegratorSettings settings;
  settings.accuracy = 1e-6;
  const double zTol = 10 * settings.accuracy * settings.absoluteScale;
  ASSERT_LT(zTol, 1e-4);
  auto integ = makeLoopIntegrator(world.system(), settings, nullptr);
  integ->initialize(s);

  std::array<bool, 3> leftBand{false, false, false}, sawSaturation{false, false, false};
  std::array<double, 3> zAtEntry{0, 0, 0};
  for (int i = 1; i <= 1000; ++i) {
    ASSERT_EQ(integ->advanceTo(0.002 * i).kind, AdvanceResult::ReachedTime);
    State si = integ->state();
    world.system().realize(si, Stage::Velocity);
    const ArmAngles q = body.armAngles(si), z = pw.pid->getIntegral(si);
    const ArmAngles tau = pw.pid->calcTorque(si);
    for (int j = 0; j < 3; ++j) {
      EXPECT_LE(std::abs(tau[j]), gains.torqueLimit[j]) << "t " << si.getTime() << " joint " << j;
      if (std::abs(tau[j]) == gains.torqueLimit[j]) sawSaturation[j] = true;
      const bool outside = std::abs(goal[j] - q[j]) > gains.integralBand;
      if (!outside && !leftBand[j]) {
        leftBand[j] = true;
        zAtEntry[j] = z[j];
      }
      // Until the error first enters the band nothing may have been integrated.
      // Allowance: the dense output of the step in which the error enters the
      // band may bend z a little before the entry (its polynomial spans the
      // kink in ż); bounded by a few absolute tolerances. Wind-up would be
      // orders larger: 2 ms of integrating e ≥ 0.15 rad gives 3e-4 rad·s.
      if (!leftBand[j]) {
        EXPECT_LE(std::abs(z[j]), zTol) << "t " << si.getTime() << " joint " << j;
      }
    }
  }
  for (int j = 0; j < 3; ++j) {
    EXPECT_TRUE(sawSaturation[j]) << "joint " << j << " never saturated: the test proves nothing";
    EXPECT_TRUE(leftBand[j]) << "joint " << j << " never reached the band";
    // at entry at most one sample interval of in-band integration: |z| ≤ band · 2 ms
    EXPECT_LE(std::abs(zAtEntry[j]), gains.integralBand * 0.002 + zTol) << "joint " << j;
  }
}

TEST(PidController, ConditionalIntegrationRuleAtOneState) {
  // ż from the definition at single states: e inside the band and not
  // saturated → ż = e; outside the band → 0; saturated with the error pushing
  // further → 0; saturated but the error pulling back → ż = e (unwinding).
  WorldParameters params;
  params.body.contact = false;
  params.gravity = false;
  PidGains gains;
  gains.setPointOmega = 0;  // the PID law itself: it tracks the goal
  PidWorld pw(params, gains);
  const World& world = *pw.world;
  State s = world.restState();
  ASSERT_EQ(world.matter().getZ(s).size(), 3);
  const ArmAngles q = world.body().armAngles(s);
  auto zdot = [&](const ArmAngles& goal, const ArmAngles& z) {
    pw.pid->setGoal(s, goal);
    pw.pid->setIntegral(s, z);
    world.system().realize(s, Stage::Acceleration);
    const Vector& zd = world.matter().getZDot(s);
    return ArmAngles{zd[0], zd[1], zd[2]};
  };
  const double e = 0.5 * gains.integralBand;  // inside the band
  const ArmAngles toward{q[0] + e, q[1] - e, q[2] + e}, away{q[0] - e, q[1] + e, q[2] - e};
  // not saturated: ż = g − q
  ArmAngles r = zdot(toward, {0, 0, 0});
  for (int j = 0; j < 3; ++j) EXPECT_EQ(r[j], toward[j] - q[j]) << "joint " << j;
  // outside the band: held
  const double far = 1.5 * gains.integralBand;
  r = zdot({q[0] + far, q[1] - far, q[2] + far}, {0, 0, 0});
  for (double v : r) EXPECT_EQ(v, 0.0);
  // saturated by the integral in the direction of the error: held
  const ArmAngles zBig{1.0, -1.0, 1.0};  // ki z = ±100, ±50 N·m ≫ limits
  r = zdot(toward, zBig);
  for (int j = 0; j < 3; ++j) ASSERT_EQ(std::abs(pw.pid->calcTorque(s)[j]), gains.torqueLimit[j]);
  for (double v : r) EXPECT_EQ(v, 0.0);
  // saturated against the error: integrated (the integral unwinds)
  r = zdot(away, zBig);
  for (int j = 0; j < 3; ++j) ASSERT_EQ(std::abs(pw.pid->calcTorque(s)[j]), gains.torqueLimit[j]);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(r[j], away[j] - q[j]) << "joint " << j;
}

// PidGains documents that the integral removes gravity offsets up to ~10 N·m:
// a proportional-only sag is τ_g / kp, so this needs kp · integralBand > τ_g,
// or an arm approaching the goal from the sagging side would stop outside the
// band with the integral never started. Here τ_g ≈ 9.4 N·m at the goal.
TEST(PidController, IntegralRemovesGravityOffsetOfTenNmFromBelow) {
  WorldParameters params;
  params.body.contact = false;
  PidWorld pw(params, PidGains{});
  const World& world = *pw.world;
  State s = world.restState();
  const ArmAngles goal{1.2, -0.3, 0.3};
  {
    State g = s;
    world.body().setArmAngles(g, goal);
    world.system().realize(g, Stage::Position);
    const ArmAngles tg = calcGravityTorque(world.matter(), world.gravity(), world.body(), g);
    ASSERT_LT(std::abs(tg[1]), 10.0);                                   // within the documented claim
    ASSERT_GT(std::abs(tg[1]), 9.0);  // a large offset: the claim's upper end
  }
  pw.pid->setGoal(s, goal);
  world.system().realize(s, Stage::Acceleration);
  IntegratorSettings settings;
  settings.accuracy = 1e-6;
  auto integ = makeLoopIntegrator(world.system(), settings, nullptr);
  integ->initialize(s);
  ASSERT_EQ(integ->advanceTo(4.0).kind, AdvanceResult::ReachedTime);
  const ArmAngles q = world.body().armAngles(integ->state());
  for (int j = 0; j < 3; ++j) EXPECT_LT(std::abs(goal[j] - q[j]), 1e-3) << "joint " << j;
}

}  // namespace
}  // namespace causact

namespace causact {
namespace {

TEST(PidController, SetPointFollowsTheCriticallyDampedFilterFromRest) {
  // s̈ = ω²(g − s) − 2ω ṡ from s(0) = rest, ṡ(0) = 0: s(t) = g + (s0 − g)(1 + ωt)e^{−ωt},
  // ṡ(t) = −(s0 − g) ω² t e^{−ωt}, whatever the arm does (PidGains::setPointOmega)
  WorldParameters params;
  params.body.contact = false;
  const PidGains gains;
  ASSERT_GT(gains.setPointOmega, 0.0);
  PidWorld pw(params, gains);
  const World& world = *pw.world;
  State s = world.restState();
  const ArmAngles s0 = world.body().arm().rest, g{0.3, 1.3, 1.2};
  for (int j = 0; j < 3; ++j) EXPECT_EQ(pw.pid->getSetPoint(s)[j], s0[j]);
  pw.pid->setGoal(s, g);
  IntegratorSettings settings;
  settings.accuracy = 1e-7;
  auto integ = makeLoopIntegrator(world.system(), settings, nullptr);
  integ->initialize(s);
  const double w = gains.setPointOmega;
  for (double t : {0.05, 0.2, 0.4, 0.8}) {
    ASSERT_EQ(integ->advanceTo(t).kind, AdvanceResult::ReachedTime);
    const ArmAngles sp = pw.pid->getSetPoint(integ->state());
    const ArmAngles rate = pw.pid->getSetPointRate(integ->state());
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(sp[j], g[j] + (s0[j] - g[j]) * (1 + w * t) * std::exp(-w * t), 1e-5)
          << "t " << t << " joint " << j;
      EXPECT_NEAR(rate[j], -(s0[j] - g[j]) * w * w * t * std::exp(-w * t), 1e-4)
          << "t " << t << " joint " << j;
    }
  }
  // a jump puts the set-point on a new goal at rest, and it stays there
  const ArmAngles g2{0.1, 1.1, 1.4};
  State jumped = integ->state();
  pw.pid->jumpToGoal(jumped, g2);
  EXPECT_EQ(pw.pid->getGoal(jumped), g2);
  auto after = makeLoopIntegrator(world.system(), settings, nullptr);
  after->initialize(jumped);
  ASSERT_EQ(after->advanceTo(jumped.getTime() + 0.3).kind, AdvanceResult::ReachedTime);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(pw.pid->getSetPoint(after->state())[j], g2[j], 1e-12) << "joint " << j;
    EXPECT_NEAR(pw.pid->getSetPointRate(after->state())[j], 0.0, 1e-12) << "joint " << j;
  }
  // without a filter the set-point is the goal
  PidGains direct;
  direct.setPointOmega = 0;
  PidWorld pd(params, direct);
  State sd = pd.world->restState();
  pd.pid->setGoal(sd, g);
  EXPECT_EQ(pd.pid->getSetPoint(sd), g);
  EXPECT_EQ(pd.world->matter().getZ(sd).size(), 3);
}

}  // namespace
}  // namespace causact
