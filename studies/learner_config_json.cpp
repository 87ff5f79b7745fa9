#include "studies/learner_config_json.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "control/trial.h"
#include "studies/cli_errors.h"

namespace causact {

using nlohmann::json;
using namespace learning;

namespace {

json scheduleJson(const ReplayParams& r) {
  return {{"store_capacity", r.storeCapacity},
          {"learning_rate", r.learningRate},
          {"epochs_per_retrain", r.epochsPerRetrain},
          {"trials_per_update", r.trialsPerUpdate},
          {"fed_jitter", r.fedJitter},
          {"balanced_store", r.balancedStore},
          {"noise",
           {{"initial", r.noise.initial},
            {"anneal_steps", r.noise.annealSteps},
            {"shape", r.noise.shape == AnnealShape::Linear ? "linear" : "exponential"},
            {"sharpness", r.noise.sharpness},
            {"clock", r.noise.clock == AnnealClock::Trial ? "trial" : "logged_item"}}},
          {"threshold",
           {{"initial", r.threshold.initial},
            {"final", r.threshold.final},
            {"rise_trials", r.threshold.riseTrials}}}};
}

json trialJson(const TrialParams& t) {
  return {{"duration_s", t.duration},
          {"removal_distance_m", t.removalDistance},
          {"reach_tolerance_rad", t.reachTolerance},
          {"settle_speed_rad_s", t.settleSpeed},
          {"settle_time_s", t.settleTime},
          {"settle_ends_last", t.settleEndsLast}};
}

/// Reads a stage's trial section; the bounds are those validateTrialSpec enforces.
void readTrial(const json& j, TrialParams& t, const std::string& path) {
  t.duration = j.at("duration_s").get<double>();
  t.removalDistance = j.at("removal_distance_m").get<double>();
  t.reachTolerance = j.at("reach_tolerance_rad").get<double>();
  t.settleSpeed = j.at("settle_speed_rad_s").get<double>();
  t.settleTime = j.at("settle_time_s").get<double>();
  if (!j.at("settle_ends_last").is_boolean())
    throw BadInput("--config: '" + path + ".settle_ends_last' must be true or false");
  t.settleEndsLast = j.at("settle_ends_last").get<bool>();
  if (!(t.duration > 0 && t.duration <= 60))
    throw BadInput("--config: '" + path + ".duration_s' must lie in (0, 60] s");
  if (!(t.removalDistance >= 0 && t.removalDistance <= 1))
    throw BadInput("--config: '" + path + ".removal_distance_m' must lie in [0, 1] m");
  if (!(t.reachTolerance > 0 && t.reachTolerance <= 1))
    throw BadInput("--config: '" + path + ".reach_tolerance_rad' must lie in (0, 1] rad");
  if (!(t.settleSpeed >= 0 && t.settleSpeed <= 10))
    throw BadInput("--config: '" + path + ".settle_speed_rad_s' must lie in [0, 10] rad/s");
  if (!(t.settleTime > 0 && t.settleTime <= 60))
    throw BadInput("--config: '" + path + ".settle_time_s' must lie in (0, 60] s");
}

json rangesJson(const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  return {{"lo", lo}, {"hi", hi}};
}

/// Copies j's values onto `into` where the keys match; rejects unknown keys.
void merge(json& into, const json& j, const std::string& path) {
  if (!j.is_object()) throw BadInput("--config: '" + path + "' must be an object");
  for (const auto& [key, value] : j.items()) {
    const std::string at = path.empty() ? key : path + "." + key;
    if (!into.contains(key)) throw BadInput("--config: unknown key '" + at + "'");
    json& target = into[key];
    if (target.is_object()) {
      merge(target, value, at);
    } else if (target.is_number() != value.is_number() || target.is_string() != value.is_string() ||
               target.is_array() != value.is_array()) {
      throw BadInput("--config: '" + at + "' has the wrong type (expected " +
                     std::string(target.type_name()) + ")");
    } else {
      target = value;
    }
  }
}

void readSchedule(const json& j, ReplayParams& r, const std::string& path) {
  r.storeCapacity = j.at("store_capacity").get<std::size_t>();
  r.learningRate = j.at("learning_rate").get<double>();
  r.epochsPerRetrain = j.at("epochs_per_retrain").get<int>();
  r.trialsPerUpdate = j.at("trials_per_update").get<int>();
  if (r.trialsPerUpdate < 1 || r.trialsPerUpdate > 64)
    throw BadInput("--config: '" + path + ".trials_per_update' must lie in [1, 64]");
  r.fedJitter = j.at("fed_jitter").get<double>();
  if (!(r.fedJitter >= 0.0 && r.fedJitter <= 1.0))
    throw BadInput("--config: '" + path + ".fed_jitter' must lie in [0, 1]");
  r.balancedStore = j.at("balanced_store").get<bool>();
  const json& n = j.at("noise");
  r.noise.initial = n.at("initial").get<double>();
  r.noise.annealSteps = n.at("anneal_steps").get<int>();
  const std::string shape = n.at("shape").get<std::string>();
  if (shape != "linear" && shape != "exponential")
    throw BadInput("--config: '" + path + ".noise.shape' must be linear or exponential");
  r.noise.shape = shape == "linear" ? AnnealShape::Linear : AnnealShape::Exponential;
  r.noise.sharpness = n.at("sharpness").get<double>();
  const std::string clock = n.at("clock").get<std::string>();
  if (clock != "trial" && clock != "logged_item")
    throw BadInput("--config: '" + path + ".noise.clock' must be trial or logged_item");
  r.noise.clock = clock == "trial" ? AnnealClock::Trial : AnnealClock::LoggedItem;
  const json& t = j.at("threshold");
  r.threshold.initial = t.at("initial").get<double>();
  r.threshold.final = t.at("final").get<double>();
  r.threshold.riseTrials = t.at("rise_trials").get<int>();
}

/// Reads {"lo": [3], "hi": [3]}; every lo must be below its hi.
void readRanges(const json& j, std::array<double, 3>& lo, std::array<double, 3>& hi,
                const std::string& path) {
  lo = j.at("lo").get<std::array<double, 3>>();
  hi = j.at("hi").get<std::array<double, 3>>();
  for (int k = 0; k < 3; ++k)
    if (!(lo[k] < hi[k]))
      throw BadInput("--config: '" + path + "': lo[" + std::to_string(k) + "] must be below hi[" +
                     std::to_string(k) + "]");
}

const char* sweepLoggingName(ProbeParams::SweepLogging l) {
  switch (l) {
    case ProbeParams::SweepLogging::All: return "all";
    case ProbeParams::SweepLogging::SweptClass: return "swept_class";
    case ProbeParams::SweepLogging::Nothing: return "nothing";
  }
  return "all";
}

json probesJson(const ProbeParams& p) {
  return {{"chain", p.chain},
          {"in_place", p.inPlace},
          {"only", p.only},
          {"sweep", p.sweep},
          {"coverage_weight", p.coverageWeight},
          {"sweep_logs", sweepLoggingName(p.sweepLogs)},
          {"confirm", p.confirm}};
}

/// Reads {"chain": int in [0, 16], "in_place": bool, "only": [names], "sweep": [names],
/// "coverage_weight": number in [0, 1], "sweep_logs": "all" | "swept_class" | "nothing",
/// "confirm": [names]};
/// `names`: what `only` and `sweep` may list, the
/// stage's `noun` (classes or objects, listed in the message); `sweeps`: whether the stage
/// has sweeps and confirmations (simple only; else `sweep` and `confirm` must be empty,
/// `coverage_weight` 0 and `sweep_logs` "all"; a class is swept or confirmed, not both).
void readProbes(const json& j, ProbeParams& p, const std::string& path,
                const std::vector<std::string>& names, const std::string& noun, bool sweeps) {
  p.chain = j.at("chain").get<int>();
  p.inPlace = j.at("in_place").get<bool>();
  if (p.chain < 0 || p.chain > 16)
    throw BadInput("--config: '" + path + ".chain' must lie in [0, 16]");
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  auto readNames = [&](const char* key) {
    const json& list = j.at(key);
    if (!list.is_array() ||
        !std::all_of(list.begin(), list.end(), [](const json& e) { return e.is_string(); }))
      throw BadInput("--config: '" + path + "." + key + "' must be a list of the stage's " + noun +
                     " (" + known + ")");
    const auto out = list.get<std::vector<std::string>>();
    for (const std::string& n : out)
      if (std::find(names.begin(), names.end(), n) == names.end())
        throw BadInput("--config: '" + path + "." + key + "' names '" + n +
                       "', not one of the stage's " + noun + " (" + known + ")");
    return out;
  };
  p.only = readNames("only");
  p.sweep = readNames("sweep");
  if (!sweeps && !p.sweep.empty())
    throw BadInput("--config: '" + path + ".sweep' must be empty (only the simple stage sweeps)");
  const json& w = j.at("coverage_weight");
  if (!w.is_number() || !(w.get<double>() >= 0.0 && w.get<double>() <= 1.0))
    throw BadInput("--config: '" + path + ".coverage_weight' must be a number in [0, 1]");
  p.coverageWeight = w.get<double>();
  if (!sweeps && p.coverageWeight != 0.0)
    throw BadInput("--config: '" + path + ".coverage_weight' must be 0 (only the simple stage sweeps)");
  const json& logs = j.at("sweep_logs");
  using SweepLogging = ProbeParams::SweepLogging;
  bool named = false;
  for (SweepLogging l : {SweepLogging::All, SweepLogging::SweptClass, SweepLogging::Nothing})
    if (logs.is_string() && logs.get<std::string>() == sweepLoggingName(l)) {
      p.sweepLogs = l;
      named = true;
    }
  if (!named)
    throw BadInput("--config: '" + path + ".sweep_logs' must be \"all\", \"swept_class\" or \"nothing\"");
  if (!sweeps && p.sweepLogs != SweepLogging::All)
    throw BadInput("--config: '" + path + ".sweep_logs' must be \"all\" (only the simple stage sweeps)");
  p.confirm = readNames("confirm");
  if (!sweeps && !p.confirm.empty())
    throw BadInput("--config: '" + path + ".confirm' must be empty (only the simple stage confirms)");
  for (const std::string& n : p.confirm)
    if (p.sweeps(n))
      throw BadInput("--config: '" + path + "' both sweeps and confirms '" + n + "'; choose one");
}

}  // namespace

json learnerConfigJson(const LearnerConfig& c) {
  return {
      {"reach",
       {{"trials", c.reach.trials},
        {"object", c.reach.object},
        {"trial", trialJson(c.reach.trial)},
        {"hidden", c.reach.hidden},
        {"percept", rangesJson(c.reach.percept.lo, c.reach.percept.hi)},
        {"goal_range_rad", rangesJson(c.reach.joints.lo, c.reach.joints.hi)},
        {"init_range", c.reach.initRange},
        {"replay", scheduleJson(c.reach.replay)},
        {"check_touch_goal", c.reach.checkTouchGoal},
        {"check_needs_touch", c.reach.checkNeedsTouch}}},
      {"simple",
       {{"trials", c.simple.trials},
        {"object", c.simple.object},
        {"trial", trialJson(c.simple.trial)},
        {"hidden", c.simple.hidden},
        {"goal_input_range_rad", rangesJson(c.simple.goalRanges.lo, c.simple.goalRanges.hi)},
        {"init_range", c.simple.initRange},
        {"code", {{"buckets", c.simple.code.buckets}, {"peak", c.simple.code.peak}, {"flank", c.simple.code.flank}}},
        {"perturbation_rad", rangesJson(c.simple.perturbation.lo, c.simple.perturbation.hi)},
        {"placement_jitter_m", c.simple.placementJitter},
        {"probes", probesJson(c.simple.probes)},
        {"replay", scheduleJson(c.simple.replay)}}},
      {"causative",
       {{"trials", c.causative.trials},
        {"trial", trialJson(c.causative.trial)},
        {"hidden", c.causative.hidden},
        {"goal_input_range_rad", rangesJson(c.causative.goalRanges.lo, c.causative.goalRanges.hi)},
        {"init_range", c.causative.initRange},
        {"code", {{"buckets", c.causative.code.buckets}, {"peak", c.causative.code.peak}, {"flank", c.causative.code.flank}}},
        {"delta1_rad", rangesJson(c.causative.delta1.lo, c.causative.delta1.hi)},
        {"delta2_rad", rangesJson(c.causative.delta2.lo, c.causative.delta2.hi)},
        {"placement_jitter_m", c.causative.placementJitter},
        {"probes", probesJson(c.causative.probes)},
        {"plan_hidden", c.causative.planHidden},
        {"plan_learning_rate", c.causative.planLearningRate},
        {"plan_steps_per_event", c.causative.planStepsPerEvent},
        {"replay", scheduleJson(c.causative.replay)}}},
  };
}

LearnerConfig applyLearnerConfigJson(LearnerConfig c, const json& overrides) {
  json merged = learnerConfigJson(c);
  merge(merged, overrides, "");
  try {
    const json& r = merged["reach"];
    c.reach.trials = r.at("trials").get<int>();
    c.reach.object = r.at("object").get<std::string>();
    c.reach.hidden = r.at("hidden").get<int>();
    readTrial(r.at("trial"), c.reach.trial, "reach.trial");
    readRanges(r.at("percept"), c.reach.percept.lo, c.reach.percept.hi, "reach.percept");
    readRanges(r.at("goal_range_rad"), c.reach.joints.lo, c.reach.joints.hi, "reach.goal_range_rad");
    c.reach.initRange = r.at("init_range").get<double>();
    readSchedule(r.at("replay"), c.reach.replay, "reach.replay");
    c.reach.checkTouchGoal = r.at("check_touch_goal").get<bool>();
    c.reach.checkNeedsTouch = r.at("check_needs_touch").get<bool>();
    if (c.reach.replay.fedJitter != 0.0)
      throw BadInput(
          "--config: 'reach.replay.fed_jitter' must be 0 (the reach network is no cascade)");
    const json& s = merged["simple"];
    c.simple.trials = s.at("trials").get<int>();
    c.simple.object = s.at("object").get<std::string>();
    c.simple.hidden = s.at("hidden").get<int>();
    readTrial(s.at("trial"), c.simple.trial, "simple.trial");
    readRanges(s.at("goal_input_range_rad"), c.simple.goalRanges.lo, c.simple.goalRanges.hi,
               "simple.goal_input_range_rad");
    c.simple.initRange = s.at("init_range").get<double>();
    c.simple.code = {s["code"]["buckets"].get<int>(), s["code"]["peak"].get<double>(),
                     s["code"]["flank"].get<double>()};
    readRanges(s.at("perturbation_rad"), c.simple.perturbation.lo, c.simple.perturbation.hi,
               "simple.perturbation_rad");
    c.simple.placementJitter = s.at("placement_jitter_m").get<double>();
    readProbes(s.at("probes"), c.simple.probes, "simple.probes", {"grasp", "slap", "punch"},
               "classes", true);
    readSchedule(s.at("replay"), c.simple.replay, "simple.replay");
    const json& k = merged["causative"];
    c.causative.trials = k.at("trials").get<int>();
    c.causative.hidden = k.at("hidden").get<int>();
    readTrial(k.at("trial"), c.causative.trial, "causative.trial");
    readRanges(k.at("goal_input_range_rad"), c.causative.goalRanges.lo, c.causative.goalRanges.hi,
               "causative.goal_input_range_rad");
    c.causative.initRange = k.at("init_range").get<double>();
    c.causative.code = {k["code"]["buckets"].get<int>(), k["code"]["peak"].get<double>(),
                        k["code"]["flank"].get<double>()};
    readRanges(k.at("delta1_rad"), c.causative.delta1.lo, c.causative.delta1.hi,
               "causative.delta1_rad");
    readRanges(k.at("delta2_rad"), c.causative.delta2.lo, c.causative.delta2.hi,
               "causative.delta2_rad");
    c.causative.planHidden = k.at("plan_hidden").get<int>();
    c.causative.planLearningRate = k.at("plan_learning_rate").get<double>();
    c.causative.planStepsPerEvent = k.at("plan_steps_per_event").get<int>();
    c.causative.placementJitter = k.at("placement_jitter_m").get<double>();
    std::vector<std::string> objectNames;
    for (const CausativeObject& o : c.causative.objects) objectNames.push_back(o.name);
    readProbes(k.at("probes"), c.causative.probes, "causative.probes", objectNames, "objects",
               false);
    readSchedule(k.at("replay"), c.causative.replay, "causative.replay");
  } catch (const json::exception& e) {
    throw BadInput(std::string("--config: ") + e.what());
  }
  for (const auto& [key, jitter] : {std::pair{"simple.placement_jitter_m", c.simple.placementJitter},
                                    std::pair{"causative.placement_jitter_m",
                                              c.causative.placementJitter}})
    if (!(jitter >= 0.0 && jitter <= 0.05))
      throw BadInput(std::string("--config: '") + key + "' must lie in [0, 0.05] m");
  for (const auto& [key, object] : {std::pair{"reach.object", c.reach.object},
                                    std::pair{"simple.object", c.simple.object}}) {
    try {
      if (object == "none") throw std::invalid_argument("a stage needs a target object");
      validateObjectName(object);
    } catch (const std::invalid_argument& e) {
      throw BadInput(std::string("--config: '") + key + "': " + e.what());
    }
  }
  for (const auto* stage : {&c.reach.trials, &c.simple.trials, &c.causative.trials})
    if (*stage < 1) throw BadInput("--config: every stage needs at least one trial");
  if (c.reach.hidden < 1 || c.simple.hidden < 1 || c.causative.hidden < 1)
    throw BadInput("--config: hidden layers need at least one unit");
  return c;
}

LearnerConfig resolveLearnerConfig(const std::string& nameOrFile) {
  if (nameOrFile == "default") return makeDefaultLearnerConfig();
  if (nameOrFile == "smoke") return makeSmokeLearnerConfig();
  if (!std::filesystem::exists(nameOrFile))
    throw BadInput("--config: '" + nameOrFile + "' is neither a preset (default, smoke) nor a file");
  std::ifstream in(nameOrFile);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw BadInput("--config: " + nameOrFile + ": " + e.what());
  }
  if (!j.is_object()) throw BadInput("--config: " + nameOrFile + ": expected a JSON object");
  std::string preset = "default";
  if (j.contains("preset")) {
    if (!j["preset"].is_string()) throw BadInput("--config: 'preset' must be a string");
    preset = j["preset"].get<std::string>();
    j.erase("preset");
  }
  if (preset != "default" && preset != "smoke")
    throw BadInput("--config: preset '" + preset + "' is unknown (default, smoke)");
  return applyLearnerConfigJson(preset == "smoke" ? makeSmokeLearnerConfig() : makeDefaultLearnerConfig(), j);
}

}  // namespace causact
