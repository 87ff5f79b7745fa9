// The trial runner: perturbation switches where the schedule defines them,
// recorded phases and goals, determinism, input validation, and a gentle
// reach that is classified as touch, and the skin forces from the target alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "biomech/arm_kinematics.h"
#include "biomech/taxel_layout.h"
#include "control/trial.h"
#include "objects/cylinder.h"

namespace causact {
namespace {

constexpr double kCylX = 0.40, kCylY = 0.0;

/// The cylinder's reference point from its definition: centre of the default
/// cylinder, (x, y, height/2) [m].
std::array<double, 3> cylinderCentre() { return {kCylX, kCylY, 0.5 * CylinderParams{}.height}; }

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

double angleNorm(const ArmAngles& a, const ArmAngles& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

ArmAngles plus(const ArmAngles& a, const ArmAngles& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }

/// A reach to the near side of the cylinder at (0.4, 0).
TrialSpec reachToCylinder() {
  TrialSpec spec;
  spec.object = "cylinder";
  spec.at = {kCylX, kCylY};
  const auto g = solvePalmCentre(spec.world.arm, spec.world.hand, {0.34, -0.02, 0.08});
  if (!g) throw std::runtime_error("goal out of reach");
  spec.schedule.goal = *g;
  spec.duration = 1.0;
  spec.sampleInterval = 0.002;
  return spec;
}

/// Linear interpolation of the recorded palm–target distance at time t.
double sampledDistanceAt(const TrialRecord& r, double t) {
  for (std::size_t i = 1; i < r.samples.size(); ++i)
    if (r.samples[i].t >= t) {
      const TrialSample &a = r.samples[i - 1], &b = r.samples[i];
      const double w = (t - a.t) / (b.t - a.t);
      return (1 - w) * distance(a.hand, cylinderCentre()) + w * distance(b.hand, cylinderCentre());
    }
  return NAN;
}

TEST(TrialRunner, PerturbationIsRemovedAtDistanceD) {
  TrialSpec spec = reachToCylinder();
  const ArmAngles delta{0.0, -0.3, 0.0};  // raises the arm
  spec.schedule.perturbations = {delta};
  spec.schedule.removalDistance = 0.12;  // not the default, so the test sees it is used
  const double d = spec.schedule.removalDistance;
  // the start is far outside d, so the removal is a crossing and not immediate
  {
    const auto rest = palmCentreAt(spec.world.arm, spec.world.hand, spec.world.arm.rest);
    ASSERT_GT(distance(rest, cylinderCentre()), 3 * d);
  }
  const TrialRecord r = runTrial(spec);
  ASSERT_EQ(r.outcome.failure, "") << r.outcome.failureMessage;
  ASSERT_EQ(r.outcome.switchTimes.size(), 1u);
  ASSERT_EQ(r.outcome.switchDistances.size(), 1u);
  const double ts = r.outcome.switchTimes[0];
  EXPECT_NEAR(r.outcome.switchDistances[0], d, 1e-4);
  // independently, from the recorded palm positions around the switch (2 ms
  // apart, the distance is smooth there: linear interpolation error ≲ 1e-4 m)
  EXPECT_NEAR(sampledDistanceAt(r, ts), d, 5e-4);

  const ArmAngles perturbed = plus(spec.schedule.goal, delta);
  int before = 0, after = 0;
  for (const TrialSample& x : r.samples) {
    ASSERT_NE(x.t, ts);
    if (x.t < ts) {
      ++before;
      EXPECT_EQ(x.phase, 0) << "t " << x.t;
      EXPECT_EQ(x.goal, perturbed) << "t " << x.t;
      EXPECT_GT(distance(x.hand, cylinderCentre()), d) << "t " << x.t;  // first crossing
    } else {
      ++after;
      EXPECT_EQ(x.phase, 1) << "t " << x.t;
      EXPECT_EQ(x.goal, spec.schedule.goal) << "t " << x.t;
    }
  }
  EXPECT_GT(before, 10);
  EXPECT_GT(after, 10);
}

TEST(TrialRunner, PerturbationThatKeepsTheHandAwayIsRemovedOnceReached) {
  // the arm raised 0.8 rad: its posture keeps the palm far outside d, so the
  // perturbation ends when that posture is reached (a via point)
  TrialSpec spec = reachToCylinder();
  const ArmAngles delta{0.0, -0.8, 0.0};
  spec.schedule.perturbations = {delta};
  spec.duration = 2.0;
  const double d = spec.schedule.removalDistance, tol = spec.schedule.reachTolerance;
  const ArmAngles perturbed = plus(spec.schedule.goal, delta);
  ASSERT_GT(distance(palmCentreAt(spec.world.arm, spec.world.hand, perturbed), cylinderCentre()),
            2 * d);
  const TrialRecord r = runTrial(spec);
  ASSERT_EQ(r.outcome.failure, "") << r.outcome.failureMessage;
  ASSERT_EQ(r.outcome.switchTimes.size(), 1u);
  EXPECT_NEAR(angleNorm(r.outcome.switchAngles[0], perturbed), tol, 1e-4);
  EXPECT_GT(r.outcome.switchDistances[0], d);
  EXPECT_EQ(r.outcome.switchCauses[0], PhaseEnd::kPosture);
  EXPECT_GE(r.outcome.firstContactTime, r.outcome.switchTimes[0]);  // then it goes to the goal
}

TEST(TrialRunner, TwoPerturbationsSwitchOnReachThenOnDistance) {
  // Algorithm 3: Δ1 holds until ‖q − (θg + Δ1)‖ = reachTolerance, then Δ2
  // until the palm is within d of the target.
  TrialSpec spec = reachToCylinder();
  const ArmAngles d1{-0.4, -0.4, 0.0}, d2{0.0, -0.2, 0.0};
  spec.schedule.perturbations = {d1, d2};
  spec.duration = 1.6;
  spec.schedule.removalDistance = 0.11;  // not the defaults
  spec.schedule.reachTolerance = 0.06;
  const double d = spec.schedule.removalDistance, tol = spec.schedule.reachTolerance;
  const TrialRecord r = runTrial(spec);
  ASSERT_EQ(r.outcome.failure, "") << r.outcome.failureMessage;
  ASSERT_EQ(r.outcome.switchTimes.size(), 2u);
  const ArmAngles g1 = plus(spec.schedule.goal, d1), g2 = plus(spec.schedule.goal, d2);
  EXPECT_NEAR(angleNorm(r.outcome.switchAngles[0], g1), tol, 1e-4);
  EXPECT_GT(r.outcome.switchDistances[0], d + 0.05);  // far from the target at the first switch
  EXPECT_NEAR(r.outcome.switchDistances[1], d, 1e-4);
  EXPECT_EQ(r.outcome.switchCauses, (std::vector<std::string>{PhaseEnd::kPosture, PhaseEnd::kDistance}));
  EXPECT_LT(r.outcome.switchTimes[0], r.outcome.switchTimes[1]);
  EXPECT_NEAR(sampledDistanceAt(r, r.outcome.switchTimes[1]), d, 5e-4);

  // the PID tracks the first goal through the set-point filter from rest,
  // s(t) = g1 + (rest − g1)(1 + ωt)e^{−ωt}, and each later goal itself (PidGains::setPointOmega)
  const double w = spec.pid.setPointOmega;
  ASSERT_GT(w, 0.0);
  const ArmAngles rest = spec.world.arm.rest;
  for (const TrialSample& x : r.samples) {
    const int expected = x.t < r.outcome.switchTimes[0] ? 0 : x.t < r.outcome.switchTimes[1] ? 1 : 2;
    ASSERT_EQ(x.phase, expected) << "t " << x.t;
    EXPECT_EQ(x.goal, expected == 0 ? g1 : expected == 1 ? g2 : spec.schedule.goal) << "t " << x.t;
    for (int j = 0; j < 3; ++j) {
      const double filtered = g1[j] + (rest[j] - g1[j]) * (1 + w * x.t) * std::exp(-w * x.t);
      EXPECT_NEAR(x.setPoint[j], expected == 0 ? filtered : x.goal[j], 1e-5)
          << "t " << x.t << " joint " << j;
    }
    if (expected == 0) {
      EXPECT_GT(angleNorm(x.q, g1), tol) << "t " << x.t;
    }
    if (expected == 1) {
      EXPECT_GT(distance(x.hand, cylinderCentre()), d) << "t " << x.t;
    }
  }
}

double speed(const TrialSample& x) {
  return std::sqrt(x.u[0] * x.u[0] + x.u[1] * x.u[1] + x.u[2] * x.u[2]);
}

/// Δ1 asks the shoulder pitch for 0.3 rad past its stop at 2.0 rad: the arm cannot reach
/// goal + Δ1.
TrialSpec pitchPastItsStop() {
  TrialSpec spec = reachToCylinder();
  spec.object = "none";
  const ArmAngles g = spec.schedule.goal;
  spec.schedule.perturbations = {{0.0, spec.world.arm.range[1].high + 0.3 - g[1], 0.0},
                                 {0.0, -0.2, 0.0}};
  spec.duration = 2.0;
  spec.pid.setPointOmega = 0;  // the unfiltered PID's fast swing, which the checks below expect
  spec.schedule.settleSpeed = 0.15;  // not the default speed (0.2) or time (0.1 s)
  spec.schedule.settleTime = 0.08;
  spec.schedule.settleEndsLast = false;  // only Δ1 may end at rest (the default)
  return spec;
}

TEST(TrialRunner, PerturbationStoppedShortOfItsPostureEndsOnceTheArmIsAtRest) {
  const TrialSpec spec = pitchPastItsStop();
  const PerturbationSchedule& ps = spec.schedule;
  const ArmAngles g1 = ps.activeGoal(0), g2 = ps.activeGoal(1);
  const TrialRecord r = runTrial(spec);
  ASSERT_EQ(r.outcome.failure, "") << r.outcome.failureMessage;
  ASSERT_GE(r.outcome.switchTimes.size(), 1u);
  EXPECT_EQ(r.outcome.switchCauses[0], PhaseEnd::kSettled);
  EXPECT_GT(angleNorm(r.outcome.switchAngles[0], g1), 0.25);  // held at the stop, short of g1
  EXPECT_GT(r.outcome.switchDistances[0], 2 * spec.schedule.removalDistance);

  // From the samples alone: the first at which every Δ1 sample of the last settleTime
  // was slower than settleSpeed; and the arm had moved fast before.
  double restStart = -1, expected = NAN, fastest = 0;
  for (const TrialSample& x : r.samples) {
    ASSERT_EQ(x.phase, 0) << "t " << x.t;
    fastest = std::max(fastest, speed(x));
    if (speed(x) >= ps.settleSpeed) {
      restStart = -1;
      continue;
    }
    if (restStart < 0) restStart = x.t;
    if (x.t - restStart >= ps.settleTime - 1e-9) {
      expected = x.t;
      break;
    }
  }
  EXPECT_GT(fastest, 1.0);
  EXPECT_DOUBLE_EQ(r.outcome.switchTimes[0], expected);
  EXPECT_LT(expected, 1.5);

  // then Δ2 holds, from the next sample on
  int delta2Samples = 0;
  for (const TrialSample& x : r.samples)
    if (x.t > expected && x.phase == 1) {
      ++delta2Samples;
      EXPECT_EQ(x.goal, g2) << "t " << x.t;
    }
  EXPECT_GT(delta2Samples, 10);
}

TEST(TrialRunner, TheRestRuleEndsTheLastPerturbationOnlyIfAskedTo) {
  TrialSpec spec = pitchPastItsStop();
  spec.schedule.perturbations.resize(1);  // Δ1 alone: the last perturbation
  const double d = spec.schedule.removalDistance;
  spec.schedule.settleEndsLast = true;
  {
    const TrialRecord r = runTrial(spec);
    ASSERT_EQ(r.outcome.failure, "") << r.outcome.failureMessage;
    ASSERT_EQ(r.outcome.switchTimes.size(), 1u);
    EXPECT_EQ(r.outcome.switchCauses[0], PhaseEnd::kSettled);
    EXPECT_GT(r.outcome.switchDistances[0], 2 * d);
  }
  spec.schedule.settleEndsLast = false;
  const TrialRecord r = runTrial(spec);
  ASSERT_EQ(r.outcome.failure, "") << r.outcome.failureMessage;
  EXPECT_TRUE(r.outcome.switchTimes.empty());
  EXPECT_LT(speed(r.samples.back()), spec.schedule.settleSpeed);  // at rest, and held there
}

TEST(TrialRunner, SettleSpeedZeroKeepsAStoppedPerturbationToTheEnd) {
  TrialSpec spec = pitchPastItsStop();
  spec.schedule.settleSpeed = 0;  // the rule off (the paper's Algorithm 3)
  const TrialRecord r = runTrial(spec);
  ASSERT_EQ(r.outcome.failure, "") << r.outcome.failureMessage;
  EXPECT_TRUE(r.outcome.switchTimes.empty());
  for (const TrialSample& x : r.samples) EXPECT_EQ(x.phase, 0) << "t " << x.t;
  EXPECT_LT(speed(r.samples.back()), 0.15);  // at rest long before the end
}

void expectSameSamples(const TrialSample& a, const TrialSample& b) {
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.goal, b.goal);
  EXPECT_EQ(a.torques.pid, b.torques.pid);
  EXPECT_EQ(a.torques.gravity, b.torques.gravity);
  EXPECT_EQ(a.torques.coriolis, b.torques.coriolis);
  EXPECT_EQ(a.hand, b.hand);
  EXPECT_EQ(a.objectInHand, b.objectInHand);
  EXPECT_EQ(a.handAngles, b.handAngles);
  EXPECT_EQ(a.regionForce, b.regionForce);
  EXPECT_EQ(a.objectDisplacement, b.objectDisplacement);
}

TEST(TrialRunner, SameSpecGivesIdenticalRecords) {
  TrialSpec spec = reachToCylinder();
  spec.schedule.perturbations = {{0.0, -0.3, 0.0}};
  const TrialRecord a = runTrial(spec), b = runTrial(spec);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    SCOPED_TRACE("sample " + std::to_string(i));
    expectSameSamples(a.samples[i], b.samples[i]);
    if (HasFailure()) break;
  }
  EXPECT_EQ(a.regionNames, b.regionNames);
  const TrialOutcome &x = a.outcome, &y = b.outcome;
  EXPECT_EQ(x.tactile.winner, y.tactile.winner);
  EXPECT_EQ(x.tactile.score, y.tactile.score);
  EXPECT_EQ(x.tactile.touchScore, y.tactile.touchScore);
  EXPECT_EQ(x.tactile.bestTouchSample, y.tactile.bestTouchSample);
  EXPECT_EQ(x.tactile.firstContactTime, y.tactile.firstContactTime);
  EXPECT_EQ(x.tactile.richScores, y.tactile.richScores);
  EXPECT_EQ(x.event.event, y.event.event);
  EXPECT_EQ(x.event.score, y.event.score);
  EXPECT_EQ(x.event.peak, y.event.peak);
  EXPECT_EQ(x.event.timeOfEvent, y.event.timeOfEvent);
  EXPECT_EQ(x.firstContactTime, y.firstContactTime);
  EXPECT_EQ(x.switchTimes, y.switchTimes);
  EXPECT_EQ(x.switchDistances, y.switchDistances);
  EXPECT_EQ(x.switchAngles, y.switchAngles);
  EXPECT_EQ(x.switchCauses, y.switchCauses);
  EXPECT_EQ(x.failure, y.failure);
  EXPECT_EQ(x.failureMessage, y.failureMessage);
  EXPECT_EQ(x.integrator, y.integrator);
  EXPECT_EQ(x.fallbackReason, y.fallbackReason);
  EXPECT_EQ(x.endTime, y.endTime);
  EXPECT_EQ(x.counters.steps, y.counters.steps);
  EXPECT_EQ(x.counters.rhsEvaluations, y.counters.rhsEvaluations);
  // the trial had contact and a switch, so the comparison covers them
  EXPECT_GE(x.firstContactTime, 0.0);
  EXPECT_EQ(x.switchTimes.size(), 1u);
}

/// validateTrialSpec throws std::invalid_argument whose message starts with `field`.
void expectRejected(const TrialSpec& spec, const std::string& field) {
  try {
    validateTrialSpec(spec);
    ADD_FAILURE() << "accepted a spec with a bad " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind(field + ":", 0), 0u) << e.what();
  }
}

TEST(TrialRunner, ValidationNamesTheBadField) {
  const TrialSpec good = reachToCylinder();
  EXPECT_NO_THROW(validateTrialSpec(good));

  TrialSpec s = good;
  s.object = "banana";
  expectRejected(s, "object");

  // Out of reach: the TableWorkspace annulus sector (r in [0.22, 0.50] m,
  // azimuth in [−0.75, 0.90] rad).
  for (const TablePlacement at : {TablePlacement{0.60, 0.0}, TablePlacement{0.10, 0.0},
                                  TablePlacement{0.30, -0.30}, TablePlacement{0.20, 0.35}}) {
    s = good;
    s.at = at;
    expectRejected(s, "at");
  }
  s = good;
  s.at = {0.45, 0.10};
  EXPECT_NO_THROW(validateTrialSpec(s));

  const auto& range = good.world.arm.range;
  for (int j = 0; j < 3; ++j) {
    s = good;
    s.schedule.goal[j] = range[j].low - 1e-3;
    expectRejected(s, "goal");
    s.schedule.goal[j] = range[j].high + 1e-3;
    expectRejected(s, "goal");
    s.schedule.goal[j] = range[j].high;  // the range is closed
    EXPECT_NO_THROW(validateTrialSpec(s)) << "joint " << j;
  }

  s = good;
  s.schedule.perturbations = {{0, -0.1, 0}, {0, -0.1, 0}, {0, -0.1, 0}};
  expectRejected(s, "perturb");
  s.schedule.perturbations.pop_back();
  EXPECT_NO_THROW(validateTrialSpec(s));

  // goal + Δ at most kGoalMargin outside a joint's range, for Δ1 and Δ2 alike
  for (int j = 0; j < 3; ++j)
    for (std::size_t k : {0, 1}) {
      s = good;
      s.schedule.perturbations = {{0, 0, 0}, {0, 0, 0}};
      s.schedule.goal[j] = range[j].high;
      s.schedule.perturbations[k][j] = kGoalMargin - 1e-6;
      EXPECT_NO_THROW(validateTrialSpec(s)) << "joint " << j;
      s.schedule.perturbations[k][j] = kGoalMargin + 1e-6;
      expectRejected(s, "perturb");
      s.schedule.goal[j] = range[j].low;
      s.schedule.perturbations[k][j] = -kGoalMargin - 1e-6;
      expectRejected(s, "perturb");
      s.schedule.perturbations[k][j] = 1e6;  // the hostile case: a goal a million radians away
      expectRejected(s, "perturb");
    }

  for (double duration : {0.0, -1.0}) {
    s = good;
    s.duration = duration;
    expectRejected(s, "duration");
  }
  // runTrial validates too
  s = good;
  s.object = "banana";
  EXPECT_THROW(runTrial(s), std::invalid_argument);
}

TEST(TrialRunner, GentleSideReachIsATouch) {
  // Palm centre 6.4 cm short of the cylinder's axis along the arm and 8 cm to
  // its right, at 8.5 cm: the relaxed fingers curl round onto the cylinder's
  // right side and rest there (the posture of ScriptedContact's fingertip
  // touch, reached here by the PID from rest).
  TrialSpec spec;
  spec.object = "cylinder";
  spec.at = {kCylX, kCylY};
  const double az = std::atan2(kCylY, kCylX);
  const double along = -0.064, normal = -0.080;
  const auto g = solvePalmCentre(
      spec.world.arm, spec.world.hand,
      {kCylX + along * std::cos(az) - normal * std::sin(az), kCylY + along * std::sin(az) + normal * std::cos(az), 0.085});
  ASSERT_TRUE(g.has_value());
  spec.schedule.goal = *g;
  spec.duration = 1.5;
  spec.pid.setPointOmega = 0;  // unfiltered: the hand arrives fast enough to press the fingers
  const TrialRecord r = runTrial(spec);
  ASSERT_EQ(r.outcome.failure, "") << r.outcome.failureMessage;
  EXPECT_GE(r.outcome.firstContactTime, 0.0);
  EXPECT_EQ(r.outcome.tactile.winner, TactileClass::Touch);
  EXPECT_GT(r.outcome.tactile.touchScore, 0.0);
  for (double rich : r.outcome.tactile.richScores) EXPECT_EQ(rich, 0.0);
  EXPECT_TRUE(r.outcome.switchTimes.empty());

  // Where the cylinder is in the hand frame H: a rigid change of frame keeps its
  // distance to the palm centre, (palmLength/2, palmThickness/2, 0) in H; at the end
  // the fingers rest on it, so it lies ahead of the palm centre along the hand (+x)
  // on the palmar side (+y).
  const HandParameters& hand = spec.world.hand;
  const std::array<double, 3> palmCentre_H{0.5 * hand.palmLength, 0.5 * hand.palmThickness, 0.0};
  for (const TrialSample& x : r.samples)
    ASSERT_NEAR(distance(x.objectInHand, palmCentre_H), distance(x.hand, cylinderCentre()), 1e-9) << x.t;
  EXPECT_GT(r.samples.back().objectInHand[0], palmCentre_H[0]);
  EXPECT_GT(r.samples.back().objectInHand[1], palmCentre_H[1]);
  // The passive hand's angles: wrist (2) then base and distal of each digit, relaxed at the start.
  const std::vector<double>& first = r.samples.front().handAngles;
  ASSERT_EQ(first.size(), 2 + 2 * hand.digits.size());
  for (std::size_t d = 0; d < hand.digits.size(); ++d) {
    EXPECT_NEAR(first[2 + 2 * d], hand.digits[d].restBase, 1e-9) << hand.digits[d].name;
    EXPECT_NEAR(first[3 + 2 * d], hand.digits[d].restDistal, 1e-9) << hand.digits[d].name;
  }
  // by the end the fingers are pressed away from their rest posture
  double moved = 0.0;
  for (std::size_t k = 4; k < first.size(); ++k)
    moved = std::max(moved, std::abs(r.samples.back().handAngles[k] - first[k]));
  EXPECT_GT(moved, 0.01);
}

TEST(TrialRunner, ObjectForcesAreTheTargetsShareOfTheSkinForce) {
  // The per-region forces from the target alone are what the tactile classes read:
  // never more than the force from all contacts, and the best touch score recomputed
  // from them is the outcome's.
  const TrialSpec spec = reachToCylinder();
  const TrialRecord r = runTrial(spec);
  ASSERT_EQ(r.outcome.failure, "") << r.outcome.failureMessage;
  const std::vector<SkinRegion> regions = makeTaxelLayout(spec.world.hand).regions;
  double best = 0.0, mostOnObject = 0.0;
  for (const TrialSample& x : r.samples) {
    ASSERT_EQ(x.objectRegionForce.size(), r.regionNames.size());
    ASSERT_EQ(x.regionForce.size(), r.regionNames.size());
    for (std::size_t k = 0; k < x.regionForce.size(); ++k) {
      EXPECT_GE(x.objectRegionForce[k], 0.0);
      EXPECT_LE(x.objectRegionForce[k], x.regionForce[k] + 1e-12) << r.regionNames[k] << " at " << x.t;
      mostOnObject = std::max(mostOnObject, x.objectRegionForce[k]);
    }
    TactileFrame f;
    f.t = x.t;
    f.regionForce = x.objectRegionForce;
    f.regionPush.assign(regions.size(), {0.0, 0.0, 0.0});
    best = std::max(best, touchScore(regions, f, spec.tactile));
  }
  EXPECT_GT(mostOnObject, 0.3) << "the reach presses the cylinder";
  EXPECT_DOUBLE_EQ(best, r.outcome.tactile.touchScore);

  // With no object, nothing is on the target, while the hand pressed onto the table
  // still feels it in the any-contact forces.
  TrialSpec table = spec;
  table.object = "none";
  const auto low = solvePalmCentre(table.world.arm, table.world.hand, {0.34, -0.02, 0.02});
  ASSERT_TRUE(low.has_value());
  table.schedule.goal = *low;
  const TrialRecord t = runTrial(table);
  ASSERT_EQ(t.outcome.failure, "") << t.outcome.failureMessage;
  double onTable = 0.0;
  for (const TrialSample& x : t.samples) {
    for (double f : x.objectRegionForce) ASSERT_EQ(f, 0.0);
    for (double f : x.regionForce) onTable = std::max(onTable, f);
  }
  EXPECT_GT(onTable, 0.3) << "a palm centre 2 cm above the table presses the hand's edge on it";
  EXPECT_EQ(t.outcome.tactile.winner, TactileClass::None);
}

TEST(TrialRunner, EvaluationBudgetEndsAStalledTrialAsAnIntegratorFailure) {
  for (IntegratorKind kind : {IntegratorKind::Cvode, IntegratorKind::CPodes, IntegratorKind::RKMerson}) {
    TrialSpec spec = reachToCylinder();
    spec.integrator.kind = kind;
    spec.integrator.fallback = std::nullopt;  // this integrator's own failure
    spec.integrator.maxRhsEvaluations = 300;  // a healthy 1 s reach takes thousands
    const TrialRecord r = runTrial(spec);
    EXPECT_EQ(r.outcome.failure, TrialFailure::kIntegrator) << toString(kind);
    EXPECT_LT(r.outcome.endTime, spec.duration) << toString(kind);
    EXPECT_LE(r.outcome.counters.rhsEvaluations, 300 + 200) << toString(kind);  // stops soon after
    if (kind == IntegratorKind::Cvode) {  // the message says why it stalled
      EXPECT_NE(r.outcome.failureMessage.find("equations-of-motion evaluations at t = "),
                std::string::npos) << r.outcome.failureMessage;
      EXPECT_NE(r.outcome.failureMessage.find(" Newton convergence failures, "), std::string::npos)
          << r.outcome.failureMessage;
    }
  }
}

// An anti-damped loop (a derivative gain of −10⁵ N·m·s/rad with the torque limits lifted)
// drives the arm's speeds up by e-folds of microseconds: whichever integrator runs, the trial
// is labelled diverged, says what ran away, and stops within a few thousand evaluations
// instead of integrating the runaway to the end of its budget.
TEST(TrialRunner, ARunawayLoopIsLabelledDivergedAndStopsAtOnce) {
  TrialSpec spec = reachToCylinder();
  spec.pid.kd = {-1e5, -1e5, -1e5};
  spec.pid.torqueLimit = {1e12, 1e12, 1e12};
  for (IntegratorKind kind : {IntegratorKind::Cvode, IntegratorKind::CPodes, IntegratorKind::RKMerson}) {
    TrialSpec alone = spec;
    alone.integrator.kind = kind;
    alone.integrator.fallback = std::nullopt;
    const TrialRecord r = runTrial(alone);
    EXPECT_EQ(r.outcome.failure, TrialFailure::kDiverged) << toString(kind) << ": " << r.outcome.failureMessage;
    EXPECT_NE(r.outcome.failureMessage.find("speed u["), std::string::npos)
        << toString(kind) << ": " << r.outcome.failureMessage;
    EXPECT_LT(r.outcome.endTime, 0.1) << toString(kind);
    EXPECT_LT(r.outcome.counters.rhsEvaluations, 10'000) << toString(kind);  // the budget is 100 000
    for (const TrialSample& x : r.samples)  // nothing of the runaway is in the record
      for (double u : x.u) EXPECT_LE(std::abs(u), alone.integrator.runawaySpeed) << toString(kind);
  }
  // the fallback diverges too; the reason names the first run's label
  const TrialRecord r = runTrial(spec);
  EXPECT_EQ(r.outcome.failure, TrialFailure::kDiverged);
  if (r.outcome.integrator == IntegratorKind::RKMerson) {
    EXPECT_EQ(r.outcome.fallbackReason.rfind("cvode diverged: speed u[", 0), 0u) << r.outcome.fallbackReason;
  }
  // the ordinary gains: the same reach runs to its end
  const TrialRecord healthy = runTrial(reachToCylinder());
  EXPECT_EQ(healthy.outcome.failure, "") << healthy.outcome.failureMessage;
  EXPECT_DOUBLE_EQ(healthy.outcome.endTime, reachToCylinder().duration);
}

// A causative training trial of the revision-7 seed-1 curriculum (trial 300, plates at seen6)
// whose Δ1 presses the palm on the table at ~50 N while the arm swings it sideways: CVODE's
// Newton iteration stops converging (thousands of convergence failures), and the trial runs
// again with the fallback RK-Merson, which integrates it to the end in ~6 400 evaluations.
TEST(TrialRunner, IntegratorCountersAddUpOverThePhaseSwitches) {
  // CVODE's own counters restart at each CVodeReInit (a phase switch); the record's counters
  // are the trial's totals. A difference-quotient Jacobian costs one evaluation per state
  // component, the same for every trial of one system; each (re)start forms a Jacobian.
  const TrialRecord reach = runTrial(reachToCylinder());
  TrialSpec strike = reachToCylinder();
  strike.schedule.perturbations = {{0.2, -0.4, 0.0}, {-0.1, 0.2, 0.0}};
  const TrialRecord struck = runTrial(strike);
  ASSERT_EQ(struck.outcome.failure, "") << struck.outcome.failureMessage;
  const IntegratorCounters& a = reach.outcome.counters;
  const IntegratorCounters& b = struck.outcome.counters;
  EXPECT_EQ(a.restarts, 0);
  EXPECT_EQ(b.restarts, static_cast<std::int64_t>(struck.outcome.switchTimes.size()));
  ASSERT_GE(b.restarts, 2);
  for (const IntegratorCounters& c : {a, b}) {
    ASSERT_GT(c.jacobianEvaluations, 0);
    EXPECT_EQ(c.jacobianRhsEvaluations % c.jacobianEvaluations, 0);
    EXPECT_LT(c.jacobianRhsEvaluations, c.rhsEvaluations);
    EXPECT_GE(c.newtonIterations, c.steps);  // at least one Newton iteration per step
    EXPECT_GE(c.newtonSetups, c.jacobianEvaluations);
  }
  const std::int64_t columns = a.jacobianRhsEvaluations / a.jacobianEvaluations;
  EXPECT_GE(columns, 6);  // at least the arm's three angles and three rates
  EXPECT_EQ(b.jacobianRhsEvaluations, columns * b.jacobianEvaluations);
  EXPECT_GE(b.jacobianEvaluations, b.restarts + 1);
  // Simbody's CPodes reports no Jacobian counts; RK-Merson has no Newton iteration
  strike.integrator.kind = IntegratorKind::CPodes;
  const IntegratorCounters cpodes = runTrial(strike).outcome.counters;
  EXPECT_EQ(cpodes.jacobianEvaluations, -1);
  EXPECT_GT(cpodes.newtonIterations, 0);
  strike.integrator.kind = IntegratorKind::RKMerson;
  const IntegratorCounters rk = runTrial(strike).outcome.counters;
  EXPECT_EQ(rk.newtonIterations, -1);
  EXPECT_GE(rk.rhsEvaluations, rk.steps);
}

TEST(TrialRunner, AFailedIntegrationRunsAgainWithTheFallbackIntegrator) {
  TrialSpec spec;
  spec.object = "plates";
  spec.at = {0.39230846293812643, 0.18561418002602795};
  spec.schedule.goal = {0.24413619423117949, 1.1811533693109735, 0.99376472072875544};
  spec.schedule.perturbations = {
      {-0.27502971191882852, 0.55894191312607067, -0.22907357325765143},
      {0.54311544811548185, 0.35608631492185339, 0.011238113296784924}};
  spec.schedule.removalDistance = 0.05;
  spec.pid.setPointOmega = 0;  // the revision-7 trial: the PID without a set-point filter
  spec.integrator.maxRhsEvaluations = 20'000;  // CVODE stalls long before; RK-Merson needs ~6 400

  TrialSpec alone = spec;
  alone.integrator.fallback = std::nullopt;
  const TrialRecord stalled = runTrial(alone);
  ASSERT_EQ(stalled.outcome.failure, TrialFailure::kIntegrator);
  EXPECT_EQ(stalled.outcome.integrator, IntegratorKind::Cvode);
  EXPECT_TRUE(stalled.outcome.fallbackReason.empty());
  EXPECT_NE(stalled.outcome.failureMessage.find(" Newton convergence failures, "), std::string::npos)
      << stalled.outcome.failureMessage;
  double palmOnTable = 0.0;  // what stalls it: the palm pressed down, not the object
  const auto palm = static_cast<std::size_t>(
      std::find(stalled.regionNames.begin(), stalled.regionNames.end(), "palm") -
      stalled.regionNames.begin());
  ASSERT_LT(palm, stalled.regionNames.size());
  for (const TrialSample& x : stalled.samples)
    if (x.objectRegionForce[palm] == 0.0) palmOnTable = std::max(palmOnTable, x.regionForce[palm]);
  EXPECT_GT(palmOnTable, 30.0);

  ASSERT_EQ(spec.integrator.fallback, IntegratorKind::RKMerson);  // the default
  const TrialRecord rerun = runTrial(spec);
  EXPECT_EQ(rerun.outcome.failure, "") << rerun.outcome.failureMessage;
  EXPECT_EQ(rerun.outcome.integrator, IntegratorKind::RKMerson);
  EXPECT_EQ(rerun.outcome.fallbackReason, "cvode integrator: " + stalled.outcome.failureMessage);
  EXPECT_DOUBLE_EQ(rerun.outcome.endTime, spec.duration);
  // from the start, not from where CVODE stopped: the same record as RK-Merson alone
  TrialSpec rk = alone;
  rk.integrator.kind = IntegratorKind::RKMerson;
  const TrialRecord rkAlone = runTrial(rk);
  ASSERT_EQ(rkAlone.samples.size(), rerun.samples.size());
  for (std::size_t i = 0; i < rerun.samples.size(); ++i) {
    ASSERT_EQ(rerun.samples[i].q, rkAlone.samples[i].q) << "sample " << i;
    ASSERT_EQ(rerun.samples[i].regionForce, rkAlone.samples[i].regionForce) << "sample " << i;
  }
  EXPECT_EQ(rerun.outcome.counters.steps, rkAlone.outcome.counters.steps);
  EXPECT_EQ(rerun.outcome.counters.rhsEvaluations, rkAlone.outcome.counters.rhsEvaluations);
  EXPECT_EQ(rerun.outcome.switchTimes, rkAlone.outcome.switchTimes);
  EXPECT_TRUE(rkAlone.outcome.fallbackReason.empty());

  // a healthy trial never falls back
  const TrialRecord healthy = runTrial(reachToCylinder());
  EXPECT_EQ(healthy.outcome.failure, "");
  EXPECT_EQ(healthy.outcome.integrator, IntegratorKind::Cvode);
  EXPECT_TRUE(healthy.outcome.fallbackReason.empty());
}

// When the fallback fails too, the record is the run that got further.
TEST(TrialRunner, WhenTheFallbackFailsTooTheRunThatGotFurtherIsTheRecord) {
  TrialSpec spec = reachToCylinder();
  spec.integrator.maxRhsEvaluations = 300;  // a healthy 1 s reach takes thousands: both fail
  TrialSpec cvode = spec, rk = spec;
  cvode.integrator.fallback = rk.integrator.fallback = std::nullopt;
  rk.integrator.kind = IntegratorKind::RKMerson;
  const TrialRecord a = runTrial(cvode), b = runTrial(rk);
  ASSERT_EQ(a.outcome.failure, TrialFailure::kIntegrator);
  ASSERT_EQ(b.outcome.failure, TrialFailure::kIntegrator);
  ASSERT_NE(a.outcome.endTime, b.outcome.endTime);  // so the choice is visible
  const TrialRecord r = runTrial(spec);
  EXPECT_EQ(r.outcome.failure, TrialFailure::kIntegrator);
  EXPECT_EQ(r.outcome.endTime, std::max(a.outcome.endTime, b.outcome.endTime));
  const bool cvodeFurther = a.outcome.endTime > b.outcome.endTime;
  EXPECT_EQ(r.outcome.integrator, cvodeFurther ? IntegratorKind::Cvode : IntegratorKind::RKMerson);
  EXPECT_EQ(r.outcome.failureMessage, cvodeFurther ? a.outcome.failureMessage : b.outcome.failureMessage);
  EXPECT_EQ(r.outcome.fallbackReason.empty(), cvodeFurther);
}

TEST(TrialRunner, StoppingAtFullTouchKeepsTheBestTouch) {
  TrialSpec spec = reachToCylinder();
  spec.duration = 1.5;
  const TrialRecord full = runTrial(spec);
  ASSERT_EQ(full.outcome.failure, "") << full.outcome.failureMessage;
  ASSERT_EQ(full.outcome.tactile.touchScore, 1.0) << "the reach must press a pad with ≥ 1 N";
  spec.stopAtFullTouch = true;
  const TrialRecord cut = runTrial(spec);
  ASSERT_EQ(cut.outcome.failure, "");
  EXPECT_LT(cut.outcome.endTime, full.outcome.endTime - 0.2);
  EXPECT_EQ(cut.outcome.tactile.touchScore, 1.0);
  EXPECT_EQ(cut.outcome.tactile.firstContactTime, full.outcome.tactile.firstContactTime);
  const int best = full.outcome.tactile.bestTouchSample;
  ASSERT_EQ(cut.outcome.tactile.bestTouchSample, best);
  ASSERT_EQ(static_cast<int>(cut.samples.size()), best + 1);  // ends at the best sample
  EXPECT_EQ(cut.samples[best].q, full.samples[best].q);
}

}  // namespace
}  // namespace causact
