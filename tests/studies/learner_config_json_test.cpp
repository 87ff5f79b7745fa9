// The learner configuration as JSON: round trip, overrides, rejected keys.
#include "studies/learner_config_json.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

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

/// Every field of a and b, one by one (a field the reader skips keeps its base value).
void expectSameConfig(const learning::LearnerConfig& a, const learning::LearnerConfig& b) {
  const auto trial = [](const learning::TrialParams& x, const learning::TrialParams& y) {
    EXPECT_EQ(x.duration, y.duration);
    EXPECT_EQ(x.removalDistance, y.removalDistance);
    EXPECT_EQ(x.reachTolerance, y.reachTolerance);
    EXPECT_EQ(x.settleSpeed, y.settleSpeed);
    EXPECT_EQ(x.settleTime, y.settleTime);
    EXPECT_EQ(x.settleEndsLast, y.settleEndsLast);
  };
  const auto replay = [](const learning::ReplayParams& x, const learning::ReplayParams& y) {
    EXPECT_EQ(x.storeCapacity, y.storeCapacity);
    EXPECT_EQ(x.learningRate, y.learningRate);
    EXPECT_EQ(x.epochsPerRetrain, y.epochsPerRetrain);
    EXPECT_EQ(x.noise.initial, y.noise.initial);
    EXPECT_EQ(x.noise.annealSteps, y.noise.annealSteps);
    EXPECT_EQ(x.noise.shape, y.noise.shape);
    EXPECT_EQ(x.noise.sharpness, y.noise.sharpness);
    EXPECT_EQ(x.noise.clock, y.noise.clock);
    EXPECT_EQ(x.threshold.initial, y.threshold.initial);
    EXPECT_EQ(x.threshold.final, y.threshold.final);
    EXPECT_EQ(x.threshold.riseTrials, y.threshold.riseTrials);
    EXPECT_EQ(x.trialsPerUpdate, y.trialsPerUpdate);
    EXPECT_EQ(x.fedJitter, y.fedJitter);
    EXPECT_EQ(x.balancedStore, y.balancedStore);
  };
  const auto code = [](const learning::CodeParams& x, const learning::CodeParams& y) {
    EXPECT_EQ(x.buckets, y.buckets);
    EXPECT_EQ(x.peak, y.peak);
    EXPECT_EQ(x.flank, y.flank);
  };
  const auto probes = [](const learning::ProbeParams& x, const learning::ProbeParams& y) {
    EXPECT_EQ(x.chain, y.chain);
    EXPECT_EQ(x.inPlace, y.inPlace);
    EXPECT_EQ(x.only, y.only);
    EXPECT_EQ(x.sweep, y.sweep);
    EXPECT_EQ(x.coverageWeight, y.coverageWeight);
    EXPECT_EQ(x.sweepLogs, y.sweepLogs);
    EXPECT_EQ(x.confirm, y.confirm);
  };
  const auto ranges = [](const auto& x, const auto& y) {
    EXPECT_EQ(x.lo, y.lo);
    EXPECT_EQ(x.hi, y.hi);
  };
  EXPECT_EQ(a.reach.trials, b.reach.trials);
  EXPECT_EQ(a.reach.object, b.reach.object);
  trial(a.reach.trial, b.reach.trial);
  EXPECT_EQ(a.reach.hidden, b.reach.hidden);
  EXPECT_EQ(a.reach.initRange, b.reach.initRange);
  ranges(a.reach.percept, b.reach.percept);
  ranges(a.reach.joints, b.reach.joints);
  replay(a.reach.replay, b.reach.replay);
  EXPECT_EQ(a.reach.checkTouchGoal, b.reach.checkTouchGoal);
  EXPECT_EQ(a.reach.checkNeedsTouch, b.reach.checkNeedsTouch);

  EXPECT_EQ(a.simple.trials, b.simple.trials);
  EXPECT_EQ(a.simple.object, b.simple.object);
  trial(a.simple.trial, b.simple.trial);
  EXPECT_EQ(a.simple.hidden, b.simple.hidden);
  EXPECT_EQ(a.simple.initRange, b.simple.initRange);
  code(a.simple.code, b.simple.code);
  ranges(a.simple.perturbation, b.simple.perturbation);
  ranges(a.simple.goalRanges, b.simple.goalRanges);
  EXPECT_EQ(a.simple.placementJitter, b.simple.placementJitter);
  probes(a.simple.probes, b.simple.probes);
  replay(a.simple.replay, b.simple.replay);

  EXPECT_EQ(a.causative.trials, b.causative.trials);
  trial(a.causative.trial, b.causative.trial);
  ASSERT_EQ(a.causative.objects.size(), b.causative.objects.size());
  for (std::size_t i = 0; i < a.causative.objects.size(); ++i) {
    EXPECT_EQ(a.causative.objects[i].name, b.causative.objects[i].name);
    EXPECT_EQ(a.causative.objects[i].affords, b.causative.objects[i].affords);
  }
  EXPECT_EQ(a.causative.hidden, b.causative.hidden);
  EXPECT_EQ(a.causative.initRange, b.causative.initRange);
  code(a.causative.code, b.causative.code);
  ranges(a.causative.delta1, b.causative.delta1);
  ranges(a.causative.delta2, b.causative.delta2);
  ranges(a.causative.goalRanges, b.causative.goalRanges);
  EXPECT_EQ(a.causative.placementJitter, b.causative.placementJitter);
  probes(a.causative.probes, b.causative.probes);
  replay(a.causative.replay, b.causative.replay);
  EXPECT_EQ(a.causative.planHidden, b.causative.planHidden);
  EXPECT_EQ(a.causative.planLearningRate, b.causative.planLearningRate);
  EXPECT_EQ(a.causative.planStepsPerEvent, b.causative.planStepsPerEvent);
}

/// A configuration whose every field differs from the default's (within its bounds).
learning::LearnerConfig makeEveryFieldChanged() {
  learning::LearnerConfig c = learning::makeSmokeLearnerConfig();
  const auto trial = [](learning::TrialParams& t) {
    t.duration += 0.5;
    t.removalDistance += 0.01;
    t.reachTolerance += 0.01;
    t.settleSpeed += 0.1;
    t.settleTime += 0.1;
    t.settleEndsLast = !t.settleEndsLast;
  };
  const auto replay = [](learning::ReplayParams& r) {
    r.storeCapacity += 1;
    r.learningRate += 0.01;
    r.epochsPerRetrain += 1;
    r.noise.initial += 0.5;
    r.noise.annealSteps += 1;
    r.noise.shape = learning::AnnealShape::Exponential;
    r.noise.sharpness += 1;
    r.noise.clock = learning::AnnealClock::LoggedItem;
    r.threshold.initial += 0.1;
    r.threshold.final += 0.1;
    r.threshold.riseTrials += 1;
    r.trialsPerUpdate += 1;
    r.balancedStore = !r.balancedStore;
  };
  const auto code = [](learning::CodeParams& k) {
    k.buckets += 1;
    k.peak += 0.1;
    k.flank += 0.1;
  };
  const auto shift = [](auto& ranges) {
    for (double& x : ranges.lo) x -= 0.1;
    for (double& x : ranges.hi) x += 0.1;
  };
  c.reach.trials += 1;
  c.reach.object = "lever";
  trial(c.reach.trial);
  c.reach.hidden += 1;
  c.reach.initRange += 0.1;
  shift(c.reach.percept);
  shift(c.reach.joints);
  replay(c.reach.replay);
  c.reach.checkTouchGoal = !c.reach.checkTouchGoal;
  c.reach.checkNeedsTouch = !c.reach.checkNeedsTouch;
  c.simple.trials += 1;
  c.simple.object = "door";
  trial(c.simple.trial);
  c.simple.hidden += 1;
  c.simple.initRange += 0.1;
  code(c.simple.code);
  shift(c.simple.perturbation);
  shift(c.simple.goalRanges);
  c.simple.placementJitter += 0.01;
  c.simple.probes.chain += 1;
  c.simple.probes.inPlace = !c.simple.probes.inPlace;
  c.simple.probes.only = {"punch"};
  c.simple.probes.sweep = {"grasp"};
  c.simple.probes.coverageWeight = 0.5;
  c.simple.probes.sweepLogs = learning::ProbeParams::SweepLogging::Nothing;
  c.simple.probes.confirm = {"slap"};
  replay(c.simple.replay);
  c.simple.replay.fedJitter += 0.1;
  c.causative.trials += 1;
  trial(c.causative.trial);
  c.causative.hidden += 1;
  c.causative.initRange += 0.1;
  code(c.causative.code);
  shift(c.causative.delta1);
  shift(c.causative.delta2);
  shift(c.causative.goalRanges);
  c.causative.placementJitter += 0.01;
  c.causative.probes.chain += 1;
  c.causative.probes.inPlace = !c.causative.probes.inPlace;
  c.causative.probes.only = {"door"};
  replay(c.causative.replay);
  c.causative.replay.fedJitter += 0.1;
  c.causative.planHidden += 1;
  c.causative.planLearningRate += 0.1;
  c.causative.planStepsPerEvent += 1;
  return c;
}

TEST(LearnerConfigJson, TheDefaultsJsonReadOntoAnotherBaseIsTheDefault) {
  const auto defaults = learning::makeDefaultLearnerConfig();
  const auto smoke = learning::makeSmokeLearnerConfig();
  ASSERT_NE(smoke.reach.trials, defaults.reach.trials);  // the base differs from the result
  expectSameConfig(applyLearnerConfigJson(smoke, learnerConfigJson(defaults)), defaults);
  // a base that differs in every field, so that a field the tables miss keeps its value
  const auto other = makeEveryFieldChanged();
  ASSERT_EQ(learnerConfigJson(applyLearnerConfigJson(defaults, learnerConfigJson(other))),
            learnerConfigJson(other));  // `other` is a valid configuration
  ASSERT_NE(other.simple.hidden, defaults.simple.hidden);
  expectSameConfig(applyLearnerConfigJson(other, learnerConfigJson(defaults)), defaults);
}

/// Changes every value of a written configuration to another one within its bounds,
/// except those one stage must keep (the reach network's fed jitter, the causative stage's
/// sweeps and confirmations).
void changeEveryValue(nlohmann::json& j, const std::string& path) {
  const std::map<std::string, nlohmann::json> replaced{
      {"reach.object", "lever"},
      {"simple.object", "door"},
      {"simple.probes.only", {"punch"}},
      {"simple.probes.sweep", {"grasp"}},
      {"simple.probes.confirm", {"slap"}},
      {"simple.probes.sweep_logs", "nothing"},
      {"causative.probes.only", {"door", "plates"}}};
  const std::set<std::string> kept{"reach.replay.fed_jitter", "causative.probes.sweep",
                                   "causative.probes.confirm", "causative.probes.sweep_logs",
                                   "causative.probes.coverage_weight"};
  for (auto& [key, v] : j.items()) {
    const std::string at = path.empty() ? key : path + "." + key;
    if (kept.count(at)) continue;
    if (replaced.count(at)) {
      v = replaced.at(at);
    } else if (v.is_object()) {
      changeEveryValue(v, at);
    } else if (key == "shape") {
      v = "exponential";
    } else if (key == "clock") {
      v = "logged_item";
    } else if (v.is_boolean()) {
      v = !v.get<bool>();
    } else if (v.is_number_integer()) {
      v = v.get<long long>() + 1;
    } else if (v.is_number_float()) {
      v = v.get<double>() + 0.01;
    } else if (v.is_array() && v.size() == 3) {  // a range end: lo and hi both move
      for (auto& x : v) x = x.get<double>() + 0.01;
    } else {
      ADD_FAILURE() << "no change for '" << at << "'";
    }
  }
}

TEST(LearnerConfigJson, EveryWrittenValueIsRead) {
  const auto defaults = learning::makeDefaultLearnerConfig();
  const nlohmann::json written = learnerConfigJson(defaults);
  nlohmann::json changed = written;
  changeEveryValue(changed, "");
  const nlohmann::json again = learnerConfigJson(applyLearnerConfigJson(defaults, changed));
  EXPECT_EQ(again, changed);
  EXPECT_NE(again, written);
}

/// The BadInput message applyLearnerConfigJson(base, overrides) throws, or "" if none.
std::string refusal(const learning::LearnerConfig& base, const nlohmann::json& overrides) {
  try {
    applyLearnerConfigJson(base, overrides);
  } catch (const BadInput& e) {
    return e.what();
  }
  return "";
}

TEST(LearnerConfigJson, WholeNumbersMustBeIntegersInTheirBounds) {
  const auto base = learning::makeDefaultLearnerConfig();
  const std::string trials = "--config: 'reach.trials' must be an integer in [1, 1000000], not ";
  EXPECT_EQ(refusal(base, nlohmann::json::parse(R"({"reach": {"trials": 4294967308}})")),
            trials + "4294967308");
  EXPECT_EQ(refusal(base, nlohmann::json::parse(R"({"reach": {"trials": 2.9}})")), trials + "2.9");
  EXPECT_EQ(refusal(base, nlohmann::json::parse(R"({"reach": {"trials": 1e300}})")),
            trials + "1e+300");
  EXPECT_EQ(refusal(base, nlohmann::json::parse(R"({"reach": {"trials": -3}})")), trials + "-3");
  EXPECT_EQ(refusal(base, nlohmann::json::parse(R"({"reach": {"trials": 2.0}})")), trials + "2.0");
  EXPECT_EQ(refusal(base, {{"simple", {{"replay", {{"store_capacity", 0}}}}}}),
            "--config: 'simple.replay.store_capacity' must be an integer in [1, 1000000], not 0");
  EXPECT_EQ(refusal(base, {{"causative", {{"replay", {{"noise", {{"anneal_steps", -1}}}}}}}}),
            "--config: 'causative.replay.noise.anneal_steps' must be an integer in [0, 10000000], "
            "not -1");
  EXPECT_EQ(refusal(base, {{"causative", {{"plan_hidden", 1001}}}}),
            "--config: 'causative.plan_hidden' must be an integer in [1, 1000], not 1001");
  EXPECT_EQ(refusal(base, {{"simple", {{"code", {{"buckets", 2}}}}}}),
            "--config: 'simple.code.buckets' must be an integer in [3, 100], not 2");
  // the ends of the bounds are inside
  const auto ends = applyLearnerConfigJson(
      base, {{"reach", {{"trials", 1}, {"hidden", 1000}, {"replay", {{"store_capacity", 1000000}}}}}});
  EXPECT_EQ(ends.reach.trials, 1);
  EXPECT_EQ(ends.reach.hidden, 1000);
  EXPECT_EQ(ends.reach.replay.storeCapacity, 1000000u);
}

TEST(LearnerConfigJson, RealsAndCodesAreChecked) {
  const auto base = learning::makeDefaultLearnerConfig();
  EXPECT_EQ(refusal(base, {{"reach", {{"replay", {{"threshold", {{"final", 1.5}}}}}}}}),
            "--config: 'reach.replay.threshold.final' must lie in [0, 1]");
  EXPECT_EQ(refusal(base, {{"simple", {{"replay", {{"learning_rate", 0.0}}}}}}),
            "--config: 'simple.replay.learning_rate' must lie in (0, 10]");
  EXPECT_EQ(refusal(base, {{"causative", {{"trial", {{"duration_s", 61}}}}}}),
            "--config: 'causative.trial.duration_s' must lie in (0, 60] s");
  EXPECT_EQ(refusal(base, {{"simple", {{"code", {{"flank", 1.0}}}}}}),
            "--config: 'simple.code.flank' must be below peak");
  EXPECT_EQ(refusal(base, {{"reach", {{"replay", {{"noise", {{"sharpness", 0}}}}}}}}),
            "--config: 'reach.replay.noise.sharpness' must lie in (0, 100]");
  EXPECT_EQ(refusal(base, {{"reach", {{"replay", {{"noise", {{"shape", "wobbly"}}}}}}}}),
            "--config: 'reach.replay.noise.shape' must be \"linear\" or \"exponential\"");
  EXPECT_EQ(refusal(base, {{"reach", {{"replay", "fast"}}}}),
            "--config: 'reach.replay' must be an object");
  EXPECT_EQ(refusal(base, {{"simple", {{"perturbation_rad", {{"lo", {0.0, 0.0, 0.9}}}}}}}),
            "--config: 'simple.perturbation_rad': lo[2] must be below hi[2]");
  EXPECT_EQ(refusal(base, {{"simple", {{"replay", {{"noise", {{"decay", 1}}}}}}}}),
            "--config: unknown key 'simple.replay.noise.decay'");
  // an integer is a fine real
  EXPECT_EQ(applyLearnerConfigJson(base, {{"simple", {{"trial", {{"duration_s", 3}}}}}})
                .simple.trial.duration,
            3.0);
}

TEST(LearnerConfigJson, ScheduleLengthsFollowTheTrialCountAFileSets) {
  const auto defaults = learning::makeDefaultLearnerConfig();
  const auto smoke = learning::makeSmokeLearnerConfig();
  // the presets: the default anneals over all trials, the smoke preset over 8 of 12
  ASSERT_EQ(defaults.reach.replay.noise.annealSteps, defaults.reach.trials);
  ASSERT_EQ(defaults.simple.replay.threshold.riseTrials, defaults.simple.trials);
  ASSERT_EQ(smoke.simple.trials, 12);
  ASSERT_EQ(smoke.simple.replay.noise.annealSteps, 8);

  const auto longer = applyLearnerConfigJson(defaults, {{"reach", {{"trials", 700}}}});
  EXPECT_EQ(longer.reach.replay.noise.annealSteps, 700);
  EXPECT_EQ(longer.reach.replay.threshold.riseTrials, 700);
  EXPECT_EQ(longer.simple.replay.noise.annealSteps, defaults.simple.replay.noise.annealSteps);

  // the preset's fraction: round(8 × 30 / 12) = 20, round(8 × 5 / 12) = round(3.33) = 3
  const auto smokeLonger = applyLearnerConfigJson(smoke, {{"simple", {{"trials", 30}}},
                                                          {"causative", {{"trials", 5}}}});
  EXPECT_EQ(smokeLonger.simple.replay.noise.annealSteps, 20);
  EXPECT_EQ(smokeLonger.simple.replay.threshold.riseTrials, 20);
  EXPECT_EQ(smokeLonger.causative.replay.noise.annealSteps, 3);
  EXPECT_EQ(smokeLonger.reach.replay.noise.annealSteps, 8);

  // a length the file sets is taken as it is; the other one follows
  const auto set = applyLearnerConfigJson(
      defaults,
      {{"causative", {{"trials", 3000}, {"replay", {{"noise", {{"anneal_steps", 700}}}}}}}});
  EXPECT_EQ(set.causative.replay.noise.annealSteps, 700);
  EXPECT_EQ(set.causative.replay.threshold.riseTrials, 3000);

  // a length alone does not move the trials, nor a written configuration anything
  const auto alone = applyLearnerConfigJson(
      defaults, {{"reach", {{"replay", {{"threshold", {{"rise_trials", 500}}}}}}}});
  EXPECT_EQ(alone.reach.trials, defaults.reach.trials);
  EXPECT_EQ(alone.reach.replay.threshold.riseTrials, 500);
  expectSameConfig(applyLearnerConfigJson(defaults, learnerConfigJson(smoke)), smoke);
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
                      "simple.probes.confirm' must be a list");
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

namespace causact {
namespace {

// The example configurations shipped in notebooks_data/configs/ (and installed beside the
// binary) load, and each changes what it says it changes from the default.
TEST(LearnerConfigJson, ShippedExampleConfigurationsLoad) {
  const std::string dir = std::string(CAUSACT_SOURCE_DIR) + "/notebooks_data/configs/";
  const learning::LearnerConfig def = learning::makeDefaultLearnerConfig();
  const learning::LearnerConfig quick = resolveLearnerConfig(dir + "quick.json");
  EXPECT_EQ(quick.reach.trials, 500);
  EXPECT_EQ(quick.simple.trials, 375);
  EXPECT_EQ(quick.causative.trials, 375);
  // the schedules follow the shorter stages at the default's fraction of their length
  EXPECT_LT(quick.reach.replay.noise.annealSteps, def.reach.replay.noise.annealSteps);
  EXPECT_EQ(quick.reach.hidden, def.reach.hidden);
  const learning::LearnerConfig six = resolveLearnerConfig(dir + "reach_six_hidden.json");
  EXPECT_EQ(six.reach.hidden, 6);
  EXPECT_EQ(learnerConfigJson(six)["simple"], learnerConfigJson(def)["simple"]);
}

/// Every leaf of a written configuration, keyed by its dotted path.
void flatten(const nlohmann::json& j, const std::string& path,
             std::map<std::string, nlohmann::json>& out) {
  for (const auto& [key, v] : j.items()) {
    const std::string at = path.empty() ? key : path + "." + key;
    if (v.is_object()) {
      flatten(v, at, out);
    } else {
      out[at] = v;
    }
  }
}

// The paper preset is the default with each extension switched off, at the values the paper's
// text gives (§2.3, Appendix Algorithms 1–3), and nothing else changed: a key that differs and
// is not listed, or a listed one at another value, fails.
TEST(LearnerConfigJson, ThePaperPresetSwitchesOffTheExtensionsAndNothingElse) {
  const nlohmann::json nothing;  // listed keys whose value the paper does not give
  const std::map<std::string, nlohmann::json> paperValues{
      {"reach.hidden", 3},  // "a hidden layer with three units"
      {"reach.check_touch_goal", false},  // Algorithm 1 logs the best touch unchecked
      {"reach.check_needs_touch", false},
      {"reach.replay.store_capacity", 200},  // "the most recent 200 logged training items"
      {"reach.replay.trials_per_update", 1},  // "after each trial, ... trained"
      {"reach.replay.noise.clock", "logged_item"},  // noise reduced when an item is logged
      {"reach.replay.noise.anneal_steps", nothing},
      {"simple.hidden", 15},  // "a single hidden layer of 15 neurons"
      {"simple.placement_jitter_m", 0.0},
      {"simple.probes.chain", 0},
      {"simple.probes.only", nlohmann::json::array()},
      {"simple.replay.fed_jitter", 0.0},
      {"simple.replay.balanced_store", false},  // discard the oldest item
      {"simple.replay.store_capacity", 200},
      {"simple.replay.trials_per_update", 1},
      {"simple.replay.noise.clock", "logged_item"},
      {"simple.replay.noise.anneal_steps", nothing},
      {"causative.hidden", 15},  // the paper's only size for a cascade network
      {"causative.placement_jitter_m", 0.0},
      {"causative.probes.chain", 0},
      {"causative.trial.settle_speed_rad_s", 0.0},  // Δ1 runs "while θ ≠ θp"
      {"causative.replay.store_capacity", 200},
      {"causative.replay.trials_per_update", 1},
      {"causative.replay.noise.clock", "logged_item"},
      {"causative.replay.noise.anneal_steps", nothing}};
  std::map<std::string, nlohmann::json> def, paper;
  flatten(learnerConfigJson(learning::makeDefaultLearnerConfig()), "", def);
  flatten(learnerConfigJson(*findLearnerPreset("paper")), "", paper);
  ASSERT_EQ(def.size(), paper.size());
  for (const auto& [key, value] : paper) {
    const auto listed = paperValues.find(key);
    if (listed == paperValues.end()) {
      EXPECT_EQ(value, def.at(key)) << key << " differs from the default but is not listed";
    } else if (!listed->second.is_null()) {
      EXPECT_EQ(value, listed->second) << key;
    }
  }
  for (const auto& [key, value] : paperValues) EXPECT_TRUE(paper.count(key)) << key;
  // the noise clock's lengths are positive: the noise falls
  for (const char* stage : {"reach", "simple", "causative"})
    EXPECT_GT(paper.at(std::string(stage) + ".replay.noise.anneal_steps").get<int>(), 0);
  // "paper" names the preset on the command line and in a file
  EXPECT_EQ(learnerConfigJson(resolveLearnerConfig("paper")),
            learnerConfigJson(resolveLearnerConfigJson({{"preset", "paper"}}, "test")));
  EXPECT_FALSE(findLearnerPreset("papers"));
}

}  // namespace
}  // namespace causact
