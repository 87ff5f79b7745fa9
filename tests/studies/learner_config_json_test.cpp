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
  // empty or inverted ranges, and objects the catalog does not have
  const nlohmann::json inverted = {{"lo", {0.0, 0.0, 0.9}}, {"hi", {1.0, 1.0, 0.5}}};
  EXPECT_THROW(applyLearnerConfigJson(base, {{"reach", {{"percept", inverted}}}}), BadInput);
  EXPECT_THROW(applyLearnerConfigJson(base, {{"simple", {{"goal_input_range_rad", inverted}}}}),
               BadInput);
  EXPECT_THROW(applyLearnerConfigJson(base, {{"reach", {{"object", "teapot"}}}}), BadInput);
  EXPECT_THROW(applyLearnerConfigJson(base, {{"simple", {{"object", "none"}}}}), BadInput);
}

TEST(LearnerConfigJson, RangesAndObjectsAreConfigurable) {
  const auto c = applyLearnerConfigJson(
      learning::makeDefaultLearnerConfig(),
      {{"reach", {{"object", "lever"}, {"percept", {{"lo", {-1, -1, 0.2}}, {"hi", {1, 1, 1.5}}}}}}});
  EXPECT_EQ(c.reach.object, "lever");
  EXPECT_EQ(c.reach.percept.lo[2], 0.2);
  EXPECT_EQ(c.reach.percept.hi[0], 1.0);
}

}  // namespace
}  // namespace causact
