// The learner configuration as JSON: round trip, overrides, rejected keys.
#include "studies/learner_config_json.h"

#include <gtest/gtest.h>

#include "control/perturbation_schedule.h"
#include "control/trial.h"
#include "studies/cli_errors.h"

namespace causact {
namespace {

/// applyLearnerConfigJson(base, overrides) throws BadInput whose message contains `key`.
void expectRefusedNaming(const learning::LearnerConfig& base, const nlohmann::json& overrides,
                         const std::string& key) {
  try {
    applyLearnerConfigJson(base, overrides);
    ADD_FAILURE() << overrides.dump() << " accepted";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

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
  for (const char* stage : {"simple", "causative"})
    for (int chain : {-1, 17})
      expectRefusedNaming(base, {{stage, {{"probes", {{"chain", chain}}}}}},
                          std::string(stage) + ".probes.chain");
  const auto probing = applyLearnerConfigJson(
      base, {{"causative", {{"probes", {{"chain", 3}, {"in_place", true}}}}}});
  EXPECT_EQ(probing.causative.probes.chain, 3);
  EXPECT_TRUE(probing.causative.probes.inPlace);
  EXPECT_EQ(probing.simple.probes.chain, base.simple.probes.chain);
  EXPECT_EQ(applyLearnerConfigJson(base, {{"simple", {{"replay", {{"fed_jitter", 0.5}}}}}})
                .simple.replay.fedJitter,
            0.5);
  for (const auto& [stage, jitter] : {std::pair{"simple", -0.1}, std::pair{"causative", 1.5},
                                      std::pair{"reach", 0.5}})
    expectRefusedNaming(base, {{stage, {{"replay", {{"fed_jitter", jitter}}}}}},
                        std::string(stage) + ".replay.fed_jitter");
  ASSERT_TRUE(base.simple.replay.balancedStore);  // the defaults: simple balanced, causative not
  ASSERT_FALSE(base.causative.replay.balancedStore);
  const auto flipped = applyLearnerConfigJson(
      base, {{"simple", {{"replay", {{"balanced_store", false}}}}},
             {"causative", {{"replay", {{"balanced_store", true}}}}}});
  EXPECT_FALSE(flipped.simple.replay.balancedStore);
  EXPECT_TRUE(flipped.causative.replay.balancedStore);
  EXPECT_FALSE(flipped.reach.replay.balancedStore);
  EXPECT_THROW(
      applyLearnerConfigJson(base, {{"simple", {{"replay", {{"balanced_store", 1.5}}}}}}),
      BadInput);
  const auto only = applyLearnerConfigJson(
      base, {{"simple", {{"probes", {{"only", {"grasp", "slap"}}}}}},
             {"causative", {{"probes", {{"only", {"door"}}}}}}});
  EXPECT_EQ(only.simple.probes.only, (std::vector<std::string>{"grasp", "slap"}));
  EXPECT_EQ(only.causative.probes.only, std::vector<std::string>{"door"});
  EXPECT_EQ(applyLearnerConfigJson(base, learnerConfigJson(only)).simple.probes.only,
            only.simple.probes.only);
  EXPECT_THROW(applyLearnerConfigJson(base, {{"simple", {{"probes", {{"only", {1}}}}}}}), BadInput);
  for (const auto& [stage, name] : {std::pair{"simple", "door"}, std::pair{"causative", "punch"}})
    expectRefusedNaming(base, {{stage, {{"probes", {{"only", {name}}}}}}},
                        std::string(stage) + ".probes.only' names '" + name);
  // sweeps and their coverage weight: the simple stage only, weight in [0, 1]
  ASSERT_TRUE(base.simple.probes.sweep.empty());
  ASSERT_EQ(base.simple.probes.coverageWeight, 0.0);
  const auto swept = applyLearnerConfigJson(
      base, {{"simple", {{"probes", {{"sweep", {"grasp"}}, {"coverage_weight", 0.75}}}}}});
  EXPECT_EQ(swept.simple.probes.sweep, std::vector<std::string>{"grasp"});
  EXPECT_EQ(swept.simple.probes.coverageWeight, 0.75);
  EXPECT_TRUE(swept.simple.probes.sweeps("grasp"));
  EXPECT_FALSE(swept.simple.probes.sweeps("slap"));
  const auto again = applyLearnerConfigJson(base, learnerConfigJson(swept));
  EXPECT_EQ(again.simple.probes.sweep, swept.simple.probes.sweep);
  EXPECT_EQ(again.simple.probes.coverageWeight, 0.75);
  expectRefusedNaming(base, {{"simple", {{"probes", {{"sweep", {"door"}}}}}}},
                      "simple.probes.sweep' names 'door");
  for (double w : {-0.1, 1.5})
    expectRefusedNaming(base, {{"simple", {{"probes", {{"coverage_weight", w}}}}}},
                        "simple.probes.coverage_weight");
  expectRefusedNaming(base, {{"causative", {{"probes", {{"sweep", {"door"}}}}}}},
                      "causative.probes.sweep");
  expectRefusedNaming(base, {{"causative", {{"probes", {{"coverage_weight", 0.5}}}}}},
                      "causative.probes.coverage_weight");
  // what sweeps log: "all" unless set, one of three names, something else for the simple
  // stage only
  using SweepLogging = learning::ProbeParams::SweepLogging;
  EXPECT_EQ(base.simple.probes.sweepLogs, SweepLogging::All);
  for (const auto& [name, value] : {std::pair{"swept_class", SweepLogging::SweptClass},
                                    std::pair{"nothing", SweepLogging::Nothing}}) {
    const auto set = applyLearnerConfigJson(base, {{"simple", {{"probes", {{"sweep_logs", name}}}}}});
    EXPECT_EQ(set.simple.probes.sweepLogs, value) << name;
    EXPECT_EQ(applyLearnerConfigJson(base, learnerConfigJson(set)).simple.probes.sweepLogs, value);
  }
  for (const nlohmann::json& bad : {nlohmann::json(false), nlohmann::json("some")})
    expectRefusedNaming(base, {{"simple", {{"probes", {{"sweep_logs", bad}}}}}},
                        "simple.probes.sweep_logs");
  expectRefusedNaming(base, {{"causative", {{"probes", {{"sweep_logs", "nothing"}}}}}},
                      "causative.probes.sweep_logs");
  // confirmations: the simple stage's classes, none swept as well
  ASSERT_TRUE(base.simple.probes.confirm.empty());
  const auto confirmed =
      applyLearnerConfigJson(base, {{"simple", {{"probes", {{"confirm", {"grasp"}}}}}}});
  EXPECT_TRUE(confirmed.simple.probes.confirms("grasp"));
  EXPECT_FALSE(confirmed.simple.probes.confirms("slap"));
  EXPECT_EQ(applyLearnerConfigJson(base, learnerConfigJson(confirmed)).simple.probes.confirm,
            std::vector<std::string>{"grasp"});
  expectRefusedNaming(base, {{"simple", {{"probes", {{"confirm", {"lever"}}}}}}},
                      "simple.probes.confirm' names 'lever");
  expectRefusedNaming(base, {{"simple", {{"probes", {{"confirm", "grasp"}}}}}},
                      "simple.probes.confirm' has the wrong type");
  expectRefusedNaming(
      base, {{"simple", {{"probes", {{"confirm", {"grasp"}}, {"sweep", {"grasp"}}}}}}},
      "both sweeps and confirms 'grasp'");
  expectRefusedNaming(base, {{"causative", {{"probes", {{"confirm", {"door"}}}}}}},
                      "causative.probes.confirm");
}

TEST(LearnerConfigJson, TrialSettingsArePerStageAndChecked) {
  const auto base = learning::makeDefaultLearnerConfig();
  // the defaults are the trial runner's and the schedule's own
  EXPECT_EQ(base.causative.trial.duration, TrialSpec{}.duration);
  EXPECT_EQ(base.simple.trial.removalDistance, PerturbationSchedule{}.removalDistance);
  EXPECT_EQ(base.causative.trial.reachTolerance, PerturbationSchedule{}.reachTolerance);
  EXPECT_EQ(base.causative.trial.settleSpeed, PerturbationSchedule{}.settleSpeed);
  EXPECT_EQ(base.causative.trial.settleTime, PerturbationSchedule{}.settleTime);
  const auto c = applyLearnerConfigJson(
      base, {{"causative", {{"trial", {{"duration_s", 3.0}, {"reach_tolerance_rad", 0.1},
                                       {"settle_speed_rad_s", 0.0}, {"settle_time_s", 0.2},
                                       {"settle_ends_last", true}}}}},
             {"simple", {{"trial", {{"removal_distance_m", 0.05}}}}}});
  EXPECT_EQ(c.causative.trial.duration, 3.0);
  EXPECT_EQ(c.causative.trial.reachTolerance, 0.1);
  EXPECT_EQ(c.causative.trial.settleSpeed, 0.0);
  EXPECT_EQ(c.causative.trial.settleTime, 0.2);
  EXPECT_TRUE(c.causative.trial.settleEndsLast);
  EXPECT_EQ(base.causative.trial.settleEndsLast, PerturbationSchedule{}.settleEndsLast);
  EXPECT_GT(base.causative.trial.settleSpeed, 0.0);  // the learner's default: on, for Δ1
  EXPECT_FALSE(base.causative.trial.settleEndsLast);
  EXPECT_EQ(c.simple.trial.settleSpeed, base.simple.trial.settleSpeed);
  EXPECT_EQ(c.causative.trial.removalDistance, base.causative.trial.removalDistance);
  EXPECT_EQ(c.simple.trial.removalDistance, 0.05);
  EXPECT_EQ(c.simple.trial.duration, base.simple.trial.duration);
  EXPECT_EQ(c.reach.trial.duration, base.reach.trial.duration);
  for (const nlohmann::json& bad :
       {nlohmann::json{{"duration_s", 0.0}}, nlohmann::json{{"duration_s", 61.0}},
        nlohmann::json{{"removal_distance_m", -0.01}}, nlohmann::json{{"reach_tolerance_rad", 0.0}},
        nlohmann::json{{"settle_speed_rad_s", -0.1}}, nlohmann::json{{"settle_time_s", 0.0}},
        nlohmann::json{{"settle_ends_last", 1}},
        nlohmann::json{{"length_s", 2.0}}})
    EXPECT_THROW(applyLearnerConfigJson(base, {{"reach", {{"trial", bad}}}}), BadInput) << bad;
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
