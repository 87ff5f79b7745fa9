// Failure mechanism labels, each forced by a constructed trial: records whose hand path and
// outcome are written by hand (each rule in isolation), and real trials whose goal misses
// the cylinder short of it or to its side.
#include "studies/failure_mechanism.h"

#include <gtest/gtest.h>

#include <vector>

namespace causact {
namespace {

/// A record whose palm centre moves in a straight line from `start` to `end` (W, z = 0.1 m),
/// the arm at `q` with goal `goal` throughout, no contact, no failure.
TrialRecord straightPath(const std::array<double, 2>& end, ArmAngles q = {0.1, 1.0, 1.0},
                         ArmAngles goal = {0.1, 1.0, 1.0},
                         const std::array<double, 2>& start = {0.2, 0.0}) {
  TrialRecord r;
  for (int i = 0; i <= 20; ++i) {
    const double f = i / 20.0;
    TrialSample s;
    s.t = 0.05 * i;
    s.hand = {start[0] + f * (end[0] - start[0]), start[1] + f * (end[1] - start[1]), 0.1};
    s.q = q;
    s.goal = goal;
    r.samples.push_back(s);
  }
  return r;
}

TrialSpec cylinderAt(double x, double y) {
  TrialSpec spec;
  spec.at = {x, y};
  return spec;
}

const RequestedOutcome kTouch{TactileClass::Touch, std::nullopt};
const RequestedOutcome kGrasp{TactileClass::Grasp, std::nullopt};
const RequestedOutcome kOpen{std::nullopt, ObjectEvent::Open};

TEST(FailureMechanism, TheHandsClosestApproachNamesWhereItMissed) {
  const TrialSpec spec = cylinderAt(0.40, 0.0);
  EXPECT_EQ(labelFailure(spec, straightPath({0.30, 0.0}), kTouch).mechanism,
            FailureMechanism::NoContactShort);
  // past it, coming from beyond on the left: closest where the path ends
  EXPECT_EQ(labelFailure(spec, straightPath({0.50, 0.0}, {0.1, 1.0, 1.0}, {0.1, 1.0, 1.0},
                                            {0.55, 0.10}),
                         kTouch)
                .mechanism,
            FailureMechanism::NoContactPast);
  // straight through the object's place without contact (over it): over, not past
  EXPECT_EQ(labelFailure(spec, straightPath({0.50, 0.0}), kTouch).mechanism,
            FailureMechanism::NoContactOver);
  EXPECT_EQ(labelFailure(spec, straightPath({0.41, 0.15}), kTouch).mechanism,
            FailureMechanism::NoContactSide);
  EXPECT_EQ(labelFailure(spec, straightPath({0.42, 0.01}), kTouch).mechanism,
            FailureMechanism::NoContactOver);
  // the target's frame turns with the placement: 45° to the left, short is toward the origin
  const double c = 0.7071067811865476;
  const TrialSpec diagonal = cylinderAt(0.40 * c, 0.40 * c);
  const FailureLabel l = labelFailure(diagonal, straightPath({0.30 * c, 0.30 * c}), kTouch);
  EXPECT_EQ(l.mechanism, FailureMechanism::NoContactShort);
  EXPECT_NEAR(l.radialOffset, -0.10, 0.02);
  EXPECT_NEAR(l.lateralOffset, 0.0, 0.03);
}

TEST(FailureMechanism, IntegratorFailureComesFirst) {
  TrialRecord r = straightPath({0.30, 0.0});
  r.outcome.failure = TrialFailure::kIntegrator;
  EXPECT_EQ(labelFailure(cylinderAt(0.4, 0), r, kTouch).mechanism,
            FailureMechanism::IntegratorFailure);
  EXPECT_FALSE(isSuccess(r, kTouch));
}

TEST(FailureMechanism, AJointHeldAtItsStopWithTheGoalBeyondIsAJointLimit) {
  const ArmParameters arm;
  const double top = arm.range[1].high;
  const TrialRecord held = straightPath({0.3, 0.0}, {0.1, top - 0.01, 1.0}, {0.1, top + 0.2, 1.0});
  EXPECT_EQ(labelFailure(cylinderAt(0.4, 0), held, kTouch, arm).mechanism,
            FailureMechanism::JointLimit);
  // near the stop but with the goal inside the range: the goal, not the stop, put it there
  const TrialRecord near = straightPath({0.3, 0.0}, {0.1, top - 0.01, 1.0}, {0.1, top - 0.2, 1.0});
  EXPECT_EQ(labelFailure(cylinderAt(0.4, 0), near, kTouch, arm).mechanism,
            FailureMechanism::NoContactShort);
}

TEST(FailureMechanism, APerturbationThatNeverEndedIsNamed) {
  TrialSpec spec = cylinderAt(0.4, 0);
  spec.schedule.perturbations = {{0.3, 0, 0}};
  TrialRecord r = straightPath({0.3, 0.0});
  EXPECT_EQ(labelFailure(spec, r, kGrasp).mechanism, FailureMechanism::PerturbationNeverRemoved);
  r.outcome.switchTimes = {0.4};  // removed: then where the hand went decides
  EXPECT_EQ(labelFailure(spec, r, kGrasp).mechanism, FailureMechanism::NoContactShort);
}

TEST(FailureMechanism, ContactWithTheWrongResultNamesWhatItGave) {
  TrialRecord r = straightPath({0.36, 0.0});
  r.outcome.firstContactTime = 0.6;
  r.outcome.tactile.winner = TactileClass::Slap;
  const FailureLabel wrong = labelFailure(cylinderAt(0.4, 0), r, kGrasp);
  EXPECT_EQ(wrong.mechanism, FailureMechanism::WrongClass);
  EXPECT_EQ(wrong.detail, "slap");
  EXPECT_FALSE(isSuccess(r, kGrasp));
  EXPECT_TRUE(isSuccess(r, kTouch));
  EXPECT_TRUE(isSuccess(r, {TactileClass::Slap, std::nullopt}));

  EXPECT_EQ(labelFailure(cylinderAt(0.4, 0), r, kOpen).mechanism,
            FailureMechanism::ContactWithoutEvent);
  r.outcome.event.event = ObjectEvent::Bend;
  const FailureLabel other = labelFailure(cylinderAt(0.4, 0), r, kOpen);
  EXPECT_EQ(other.mechanism, FailureMechanism::WrongEvent);
  EXPECT_EQ(other.detail, "bend");
  r.outcome.event.event = ObjectEvent::Open;
  EXPECT_TRUE(isSuccess(r, kOpen));
}

TEST(FailureMechanism, EveryLabelHasItsOwnName) {
  std::vector<std::string> names;
  for (int m = 0; m <= static_cast<int>(FailureMechanism::WrongEvent); ++m)
    names.push_back(toString(static_cast<FailureMechanism>(m)));
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t k = i + 1; k < names.size(); ++k) EXPECT_NE(names[i], names[k]);
}

/// A plain reach with the posture that touches the cylinder at (0.396, 0.191), the cylinder
/// placed at `at` instead.
TrialRecord plainReachTo(const TablePlacement& at, const ArmAngles& goal) {
  TrialSpec spec;
  spec.at = at;
  spec.schedule.goal = goal;
  return runTrial(spec);
}

// Real trials: the touching posture with the cylinder moved 5 cm outward stops short of it;
// turned 0.4 rad to the right of it, the hand goes to its side.
TEST(FailureMechanism, RealReachesThatMissAreShortOrToTheSide) {
  const ArmAngles touching{0.208, 1.267, 1.166};
  const TrialRecord hit = plainReachTo({0.396, 0.191}, touching);
  ASSERT_TRUE(isSuccess(hit, kTouch)) << "the reference posture must touch";
  const TrialSpec outward = cylinderAt(0.445, 0.215);
  const TrialRecord shortOf = plainReachTo(outward.at, touching);
  ASSERT_FALSE(isSuccess(shortOf, kTouch));
  EXPECT_EQ(labelFailure(outward, shortOf, kTouch).mechanism, FailureMechanism::NoContactShort);
  const TrialSpec same = cylinderAt(0.396, 0.191);
  const TrialRecord beside = plainReachTo(same.at, {-0.2, 1.267, 1.166});
  ASSERT_FALSE(isSuccess(beside, kTouch));
  EXPECT_EQ(labelFailure(same, beside, kTouch).mechanism, FailureMechanism::NoContactSide);
}

}  // namespace
}  // namespace causact
