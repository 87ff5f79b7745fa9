// The learner configuration as JSON: round trip, overrides, rejected keys.
#include "studies/learner_config_json.h"

#include <gtest/gtest.h>

#include "studies/cli_errors.h"

namespace causact {
namespace {

TEST(LearnerConfigJson, WritingThenApplyingIsTheIdentity) {
  for (const auto& preset : {learning::makeDefaultLearnerConfig(), learning::makeSmokeLearnerConfig()}) {
    const nlohmann::json j = learnerConfigJson(preset);
    EXPECT_EQ(learnerConfigJson(applyLearnerConfigJson(preset, j)), j);
  }
}

TEST(LearnerConfigJson, OverridesChangeOnlyTheirKeys) {
  const auto base = learning::makeDefaultLearnerConfig();
  const auto c = applyLearnerConfigJson(
      base, {{"reach", {{"trials", 77}, {"replay", {{"noise", {{"clock", "logged_item"}}}}}}}});
  EXPECT_EQ(c.reach.trials, 77);
  EXPECT_EQ(c.reach.replay.noise.clock, learning::AnnealClock::LoggedItem);
  EXPECT_EQ(c.reach.hidden, base.reach.hidden);
  EXPECT_EQ(c.simple.trials, base.simple.trials);
}

TEST(LearnerConfigJson, UnknownKeysAndBadValuesAreRejected) {
  const auto base = learning::makeDefaultLearnerConfig();
  EXPECT_THROW(applyLearnerConfigJson(base, {{"reach", {{"trails", 5}}}}), BadInput);
  EXPECT_THROW(applyLearnerConfigJson(base, {{"reach", {{"trials", "many"}}}}), BadInput);
  EXPECT_THROW(applyLearnerConfigJson(base, {{"reach", {{"trials", 0}}}}), BadInput);
  EXPECT_THROW(
      applyLearnerConfigJson(base, {{"simple", {{"replay", {{"noise", {{"shape", "wobbly"}}}}}}}}),
      BadInput);
  EXPECT_THROW(resolveLearnerConfig("no-such-preset-or-file"), BadInput);
}

}  // namespace
}  // namespace causact
