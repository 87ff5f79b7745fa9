// The plan activation network learns [cause, a] for the category present when a occurred.
#include "learning/plan_activation.h"

#include <gtest/gtest.h>

using namespace causact::learning;

TEST(PlanActivation, LearnsCauseThenTheEventPerCategory) {
  std::mt19937_64 rng(4);
  PlanActivationNetwork net(PlanActivationParams{}, rng);
  const std::vector<std::pair<std::string, CausativeAction>> truth{
      {"lever", CausativeAction::Bend}, {"door", CausativeAction::Open},
      {"plates", CausativeAction::Squash}};
  for (int round = 0; round < 100; ++round)
    for (const auto& [c, a] : truth) net.learn(c, a, 0.5, 1.0, 3);
  for (const auto& [c, a] : truth) {
    const ActionPlan p = net.calcPlan(c);
    EXPECT_EQ(p.steps[0], PlanUnit::Cause) << c;
    EXPECT_EQ(p.steps[1], toPlanUnit(a)) << c;
    EXPECT_EQ(p.getPlannedAction(), a) << c;
  }
  EXPECT_THROW(net.calcPlan("teapot"), std::invalid_argument);
}

TEST(PlanActivation, TargetIsCauseThenAction) {
  const Eigen::VectorXd t = PlanActivationNetwork::makeTarget(CausativeAction::Open);
  ASSERT_EQ(t.size(), 8);
  EXPECT_EQ(t[3], 1.0);  // step 1: cause
  EXPECT_EQ(t[4 + 2], 1.0);  // step 2: open
  EXPECT_EQ(t.sum(), 2.0);
}
