// The perturbation schedule's end rules, without physics (paper §2.2, Algorithm 3).
#include "control/perturbation_schedule.h"

#include <gtest/gtest.h>

namespace causact {
namespace {

PerturbationSchedule twoPerturbations() {
  PerturbationSchedule s;
  s.goal = {0.5, 0.2, 1.0};
  s.perturbations = {{0.3, 0.0, -0.4}, {0.0, 0.2, 0.0}};
  return s;
}

TEST(PerturbationSchedule, PhasesApplyGoalPlusEachDeltaThenTheGoal) {
  const PerturbationSchedule s = twoPerturbations();
  EXPECT_EQ(s.phaseCount(), 3);
  const ArmAngles g1 = s.activeGoal(0), g2 = s.activeGoal(1), g = s.activeGoal(2);
  EXPECT_DOUBLE_EQ(g1[0], 0.8);
  EXPECT_DOUBLE_EQ(g1[2], 0.6);
  EXPECT_DOUBLE_EQ(g2[1], 0.4);
  EXPECT_EQ(g, s.goal);
  EXPECT_TRUE(s.endsOnReach(0));
  EXPECT_FALSE(s.endsOnReach(1));
  EXPECT_TRUE(s.isFinal(2));
}

TEST(PerturbationSchedule, WitnessOfDeltaOneIsThePostureErrorBeyondTheTolerance) {
  const PerturbationSchedule s = twoPerturbations();
  ArmAngles q = s.activeGoal(0);
  q[0] += 0.03;
  q[1] -= 0.04;  // error 0.05 rad, exactly the tolerance
  EXPECT_NEAR(s.witness(0, q, 1.0), 0.0, 1e-12);
  q[1] -= 0.08;  // error hypot(0.03, 0.12)
  EXPECT_NEAR(s.witness(0, q, 0.0), std::hypot(0.03, 0.12) - s.reachTolerance, 1e-12);
}

TEST(PerturbationSchedule, LastPerturbationEndsAtDistanceDOrOnReachingItsPosture) {
  const PerturbationSchedule s = twoPerturbations();
  const ArmAngles far = s.goal;  // 0.2 rad from goal + Δ2
  EXPECT_NEAR(s.witness(1, far, 0.2), 0.2 - s.removalDistance, 1e-12);
  EXPECT_FALSE(s.endedByPosture(1, far, 0.05));
  EXPECT_LE(s.witness(1, far, 0.05), 0.0);
  const ArmAngles there = s.activeGoal(1);
  EXPECT_LE(s.witness(1, there, 0.5), 0.0);  // reached, hand still far
  EXPECT_TRUE(s.endedByPosture(1, there, 0.5));
  EXPECT_GT(s.witness(2, there, 0.0), 0.0);  // the goal phase never ends
}

TEST(PerturbationSchedule, RestRuleEndsOnlyThePhasesItIsAllowedTo) {
  PerturbationSchedule s = twoPerturbations();  // the defaults: Δ1 only
  EXPECT_TRUE(s.mayEndAtRest(0));   // Δ1, which Δ2 follows
  EXPECT_FALSE(s.mayEndAtRest(1));  // Δ2, the last
  EXPECT_FALSE(s.mayEndAtRest(2));  // the goal itself
  s.settleEndsLast = true;
  EXPECT_TRUE(s.mayEndAtRest(0));
  EXPECT_TRUE(s.mayEndAtRest(1));
  EXPECT_FALSE(s.mayEndAtRest(2));
  s.perturbations.resize(1);        // a simple action's single perturbation is the last
  EXPECT_TRUE(s.mayEndAtRest(0));
  s.settleEndsLast = false;
  EXPECT_FALSE(s.mayEndAtRest(0));  // the default leaves the simple stage as the paper's
  s.settleEndsLast = true;
  s.settleSpeed = 0;                // the rule off
  EXPECT_FALSE(s.mayEndAtRest(0));
}

}  // namespace
}  // namespace causact
