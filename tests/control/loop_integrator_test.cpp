// The three loop integrators: agreement on a free-motion trial, witness
// localization against an analytic crossing, and divergence reported as a
// labelled failure.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "biomech/arm_kinematics.h"
#include "control/loop_integrator.h"
#include "control/pid_controller.h"
#include "control/trial.h"
#include "control/world.h"

namespace causact {
namespace {

using namespace SimTK;

/// A reach in free space: no object, palm goal 0.25 m above the table.
TrialSpec freeReach(IntegratorKind kind, double accuracy) {
  TrialSpec spec;
  spec.object = "none";
  const auto g = solvePalmCentre(spec.world.arm, spec.world.hand, {0.30, 0.10, 0.25});
  if (!g) throw std::runtime_error("goal out of reach");
  spec.schedule.goal = *g;
  spec.duration = 1.0;
  spec.sampleInterval = 0.01;
  spec.integrator.kind = kind;
  spec.integrator.accuracy = accuracy;
  return spec;
}

double maxAngleDifference(const TrialRecord& a, const TrialRecord& b) {
  EXPECT_EQ(a.samples.size(), b.samples.size());
  double d = 0;
  for (std::size_t i = 0; i < std::min(a.samples.size(), b.samples.size()); ++i) {
    EXPECT_EQ(a.samples[i].t, b.samples[i].t);
    for (int j = 0; j < 3; ++j) d = std::max(d, std::abs(a.samples[i].q[j] - b.samples[i].q[j]));
  }
  return d;
}

void expectNoContact(const TrialRecord& r) {
  for (const TrialSample& s : r.samples) {
    EXPECT_GT(s.hand[2], 0.15);
    for (double f : s.regionForce) ASSERT_EQ(f, 0.0) << "contact at t " << s.t;
  }
}

TEST(LoopIntegrator, CvodeCPodesAndRKMersonAgreeOnAFreeReach) {
  // Each integrator keeps its local error per step below ~accuracy relative
  // (CVODE: reltol = accuracy, abstol = 1e-2·accuracy; Simbody: accuracy on
  // the weighted RMS norm). The closed loop is strongly damped (ζ ≈ 0.7–0.9)
  // so local errors do not amplify: the global error over the reach stays a
  // small multiple of accuracy × |q| (|q| ≲ 2.5 rad, a few hundred steps whose
  // errors partly cancel). Two such solutions then differ by at most
  // ~2 · 50 · accuracy · 2.5 ≈ 250 · accuracy; we allow 300 · accuracy.
  // The difference must also shrink with the tolerance (it is integration
  // error, not a difference in the equations being integrated).
  const double acc = 1e-6, bound = 300 * acc;
  const TrialRecord cv = runTrial(freeReach(IntegratorKind::Cvode, acc));
  const TrialRecord cp = runTrial(freeReach(IntegratorKind::CPodes, acc));
  const TrialRecord rk = runTrial(freeReach(IntegratorKind::RKMerson, acc));
  for (const TrialRecord* r : {&cv, &cp, &rk}) {
    ASSERT_EQ(r->outcome.failure, "") << r->outcome.failureMessage;
    expectNoContact(*r);
  }
  // the arm actually moved
  double travel = 0;
  for (int j = 0; j < 3; ++j)
    travel = std::max(travel, std::abs(cv.samples.back().q[j] - cv.samples.front().q[j]));
  ASSERT_GT(travel, 0.5);

  const double dCp = maxAngleDifference(cv, cp), dRk = maxAngleDifference(cv, rk),
               dCpRk = maxAngleDifference(cp, rk);
  EXPECT_LT(dCp, bound);
  EXPECT_LT(dRk, bound);
  EXPECT_LT(dCpRk, bound);

  const TrialRecord cvTight = runTrial(freeReach(IntegratorKind::Cvode, 1e-9));
  const TrialRecord cpTight = runTrial(freeReach(IntegratorKind::CPodes, 1e-9));
  const double dTight = maxAngleDifference(cvTight, cpTight);
  EXPECT_LT(dTight, 300 * 1e-9);
  EXPECT_LT(dTight, 0.1 * std::max(dCp, 1e-7));
  // and each loose solution is within its bound of the tight one
  EXPECT_LT(maxAngleDifference(cv, cvTight), bound);
  EXPECT_LT(maxAngleDifference(cp, cvTight), bound);
  EXPECT_LT(maxAngleDifference(rk, cvTight), bound);
  std::printf("max |dq|: cvode-cpodes %.3g, cvode-rk %.3g, cpodes-rk %.3g, tight %.3g\n", dCp, dRk,
              dCpRk, dTight);
}

/// The elbow alone (everything else locked, gravity off) under a PD step:
/// I θ'' + c θ' + k θ = k θg, whose solution is known in closed form.
struct ElbowStep {
  PidController* pid = nullptr;
  std::shared_ptr<WitnessSlot> slot = std::make_shared<WitnessSlot>();
  std::unique_ptr<World> world;
  State start;
  double I = 0, c = 0, k = 0, theta0 = 1.0, thetaG = 1.2;

  explicit ElbowStep(PidController::Feedforward ff = {}) {
    WorldParameters params;
    params.gravity = false;
    params.body.contact = false;
    PidGains gains;
    gains.setPointOmega = 0;  // the analytic second-order system tracks the goal itself
    gains.ki = {0, 0, 0};
    gains.kd[2] = 1.0;
    world = std::make_unique<World>(params, nullptr, TablePlacement{0.35, 0.0},
                                    [&](MultibodySystem& system, GeneralForceSubsystem& forces,
                                        const ArmHand& body) {
                                      pid = new PidController(system.getMatterSubsystem(), body,
                                                              gains, ff);
                                      Force::Custom(forces, pid);
                                      addWitnessTrigger(system, slot);
                                    });
    const ArmHand& body = world->body();
    start = world->restState();
    body.setArmAngles(start, {0.2, 0.3, theta0});
    body.upperArm().lock(start);
    body.palm().lock(start);
    for (std::size_t d = 0; d < body.hand().digits.size(); ++d) {
      body.proximal(d).lock(start);
      body.distal(d).lock(start);
    }
    pid->setGoal(start, {0.2, 0.3, thetaG});
    world->system().realize(start, Stage::Acceleration);
    Matrix M;
    world->matter().calcM(start, M);
    const int e = body.armUIndices(start)[2];
    I = M(e, e);
    c = gains.kd[2] + body.arm().jointDamping;
    k = gains.kp[2];
  }
  double theta(double t) const {
    const double wn = std::sqrt(k / I), zeta = c / (2 * std::sqrt(k * I));
    const double wd = wn * std::sqrt(1 - zeta * zeta);
    return thetaG + (theta0 - thetaG) * std::exp(-zeta * wn * t) *
                        (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
  }
};

void witnessCrossing(IntegratorKind kind) {
  ElbowStep sys;
  ASSERT_LT(sys.c / (2 * std::sqrt(sys.k * sys.I)), 1.0);
  const ArmHand& body = sys.world->body();
  // Witness: the elbow passes θ* = θ0 + 0.75 (θg − θ0) on its first rise.
  const double level = sys.theta0 + 0.75 * (sys.thetaG - sys.theta0);
  sys.slot->witness = [&](const State& s) { return level - body.forearm().getOneQ(s, 0); };
  // analytic crossing time by bisection on the first rise (θ is monotone
  // from 0 up to the first peak at π/ωd)
  const double zeta = sys.c / (2 * std::sqrt(sys.k * sys.I));
  const double wd = std::sqrt(sys.k / sys.I) * std::sqrt(1 - zeta * zeta);
  double lo = 0, hi = Pi / wd;
  ASSERT_GT(sys.theta(hi), level);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (sys.theta(mid) < level ? lo : hi) = mid;
  }
  const double tStar = 0.5 * (lo + hi);

  const double acc = 1e-7;
  IntegratorSettings settings;
  settings.kind = kind;
  settings.accuracy = acc;
  auto integ = makeLoopIntegrator(sys.world->system(), settings, sys.slot);
  integ->initialize(sys.start);
  // output times every 10 ms, as a trial does; the crossing lies between two
  AdvanceResult r;
  double trajErr = 0;  // the integrator's own error at the outputs before the crossing
  for (int i = 1; i <= 100; ++i) {
    r = integ->advanceTo(0.01 * i);
    if (r.kind != AdvanceResult::ReachedTime) break;
    const State& si = integ->state();
    ASSERT_LT(si.getTime(), tStar);
    trajErr = std::max(trajErr, std::abs(body.forearm().getOneQ(si, 0) - sys.theta(si.getTime())));
  }
  ASSERT_EQ(r.kind, AdvanceResult::WitnessCrossed) << toString(kind) << " " << r.message;
  const State& s = integ->state();
  const double tc = s.getTime();
  const double thetaRate = (sys.theta(tStar + 1e-6) - sys.theta(tStar - 1e-6)) / 2e-6;
  // Localization "to the integrator's accuracy": the witness at the reported
  // state is within accuracy of zero (θ in rad, |θ| ~ 1). The reported time
  // then differs from the analytic t* only by the trajectory's own error
  // (measured above, itself a modest multiple of accuracy) over θ', plus the
  // localization allowance.
  EXPECT_LT(trajErr, 50 * acc) << toString(kind);
  EXPECT_NEAR(body.forearm().getOneQ(s, 0), level, acc) << toString(kind);
  EXPECT_NEAR(tc, tStar, (2 * trajErr + acc) / std::abs(thetaRate)) << toString(kind);
  std::printf("%s: t* %.9f, reported %.9f (Δt %.2g s), θ − θ* = %.2g rad, trajectory error %.2g rad\n",
              toString(kind), tStar, tc, tc - tStar, body.forearm().getOneQ(s, 0) - level, trajErr);

  // after the crossing the caller clears the witness and continues: the
  // trajectory continues on the analytic solution
  sys.slot->witness = {};
  integ->reinitialize();
  ASSERT_EQ(integ->advanceTo(0.5).kind, AdvanceResult::ReachedTime);
  EXPECT_NEAR(body.forearm().getOneQ(integ->state(), 0), sys.theta(0.5), 1e-5);
}

TEST(LoopIntegrator, WitnessCrossingIsLocalizedCvode) { witnessCrossing(IntegratorKind::Cvode); }
TEST(LoopIntegrator, WitnessCrossingIsLocalizedCPodes) { witnessCrossing(IntegratorKind::CPodes); }
TEST(LoopIntegrator, WitnessCrossingIsLocalizedRKMerson) {
  witnessCrossing(IntegratorKind::RKMerson);
}

void nanFeedforwardFails(IntegratorKind kind) {
  // A feed-forward that becomes NaN at t = 0.05 s: the right-hand side is no
  // longer finite and no step can pass that time.
  ElbowStep sys([](const State& s) {
    const double v = s.getTime() < 0.05 ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    return ArmAngles{v, v, v};
  });
  IntegratorSettings settings;
  settings.kind = kind;
  settings.accuracy = 1e-6;
  // CVODE never fails by itself here: it creeps up to t = 0.05 with ever
  // smaller successful steps ("t + h = t ... will continue anyway"), and the
  // backend reports Failed only when the step budget is spent. The budget is
  // kept small so the test is fast (the default 2e6 would take ~15 min; see
  // the report). CPodes and RK-Merson stop on their own.
  settings.maxSteps = 2000;
  auto integ = makeLoopIntegrator(sys.world->system(), settings, nullptr);
  integ->initialize(sys.start);
  AdvanceResult r;
  ASSERT_NO_THROW(r = integ->advanceTo(0.04));
  ASSERT_EQ(r.kind, AdvanceResult::ReachedTime);
  ASSERT_NO_THROW(r = integ->advanceTo(0.2));
  EXPECT_EQ(r.kind, AdvanceResult::Failed) << toString(kind);
  EXPECT_FALSE(r.message.empty());
  // CVODE saw the non-finite derivatives itself; Simbody's integrators do not say
  if (kind == IntegratorKind::Cvode) {
    EXPECT_TRUE(r.diverged) << r.message;
  }
  if (r.kind != AdvanceResult::Failed) {
    // whatever it did, it must not report a non-finite state as a success
    const Vector& y = integ->state().getY();
    bool finite = true;
    for (int i = 0; i < y.size(); ++i) finite = finite && std::isfinite(y[i]);
    EXPECT_TRUE(finite) << toString(kind) << " reached t=" << integ->state().getTime()
                        << " with a non-finite state";
  }
  std::printf("%s: %s\n", toString(kind), r.message.c_str());
}

TEST(LoopIntegrator, NaNFeedforwardIsAFailureCvode) { nanFeedforwardFails(IntegratorKind::Cvode); }
TEST(LoopIntegrator, NaNFeedforwardIsAFailureCPodes) { nanFeedforwardFails(IntegratorKind::CPodes); }
TEST(LoopIntegrator, NaNFeedforwardIsAFailureRKMerson) {
  nanFeedforwardFails(IntegratorKind::RKMerson);
}

TEST(LoopIntegrator, DivergingTrialEndsLabelledDivergedAtTheRunaway) {
  // Anti-damping feedback (kd < 0) with no effective torque limit: the loop is
  // unstable and |u| grows exponentially (rate ~|kd|/I ≳ 10³ /s) until the
  // state overflows. CVODE follows the growth; the first accepted step faster than
  // runawaySpeed ends the trial as diverged, long before the step budget (5000, ≥ 10×
  // what the healthy reach needs, checked below) or the trial's end.
  TrialSpec healthy = freeReach(IntegratorKind::Cvode, 1e-4);
  healthy.integrator.maxSteps = 5000;
  const TrialRecord ok = runTrial(healthy);
  ASSERT_EQ(ok.outcome.failure, "");
  ASSERT_LE(10 * ok.outcome.counters.steps, healthy.integrator.maxSteps);
  double uHealthy = 0;
  for (const TrialSample& x : ok.samples)
    for (double u : x.u) uHealthy = std::max(uHealthy, std::abs(u));
  ASSERT_LT(10 * uHealthy, healthy.integrator.runawaySpeed);

  TrialSpec spec = healthy;
  spec.integrator.fallback = std::nullopt;  // CVODE's own failure
  spec.pid.kd = {-200, -200, -200};
  spec.pid.torqueLimit = {1e300, 1e300, 1e300};
  spec.duration = 5.0;
  spec.sampleInterval = 0.001;  // the growth happens within ~10 ms
  TrialRecord r;
  ASSERT_NO_THROW(r = runTrial(spec));
  EXPECT_EQ(r.outcome.failure, TrialFailure::kDiverged);
  EXPECT_NE(r.outcome.failureMessage.find("speed u["), std::string::npos) << r.outcome.failureMessage;
  EXPECT_LT(r.outcome.endTime, 1.0);
  EXPECT_LT(r.outcome.counters.steps, healthy.integrator.maxSteps);
  ASSERT_FALSE(r.samples.empty());
  EXPECT_EQ(r.outcome.endTime, r.samples.back().t);
  // the record stops short of the runaway (the light hand's speeds run away first)
  double uMax = 0;
  for (const TrialSample& x : r.samples)
    for (double u : x.u) uMax = std::max(uMax, std::abs(u));
  EXPECT_LE(uMax, spec.integrator.runawaySpeed);
  std::printf("healthy |u| ≤ %.3g; recorded up to %.3g rad/s by t=%g, %lld steps: %s\n", uHealthy,
              uMax, r.outcome.endTime, static_cast<long long>(r.outcome.counters.steps),
              r.outcome.failureMessage.c_str());
}

// IntegratorSettings::maxSteps ("internal steps per trial before giving up")
// ends every backend's trial as a labelled failure. CPodes may finish the
// internal step it is in and count a few more than its internal step limit.
TEST(LoopIntegrator, MaxStepsIsHonouredByEveryBackend) {
  for (IntegratorKind kind : {IntegratorKind::Cvode, IntegratorKind::CPodes, IntegratorKind::RKMerson}) {
    TrialSpec spec = freeReach(kind, 1e-4);  // needs 250–400 steps
    spec.integrator.fallback = std::nullopt;   // this backend's own failure
    spec.integrator.maxSteps = 50;
    const TrialRecord r = runTrial(spec);
    EXPECT_EQ(r.outcome.failure, TrialFailure::kIntegrator) << toString(kind);
    EXPECT_LE(r.outcome.counters.steps, 50 + 10) << toString(kind);
  }
}

}  // namespace
}  // namespace causact
