#include "studies/stage_checkpoint.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "causact/version.h"
#include "studies/cli_errors.h"
#include "studies/learner_config_json.h"

namespace causact {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json recordJson(const learning::TrialRecord& r) {
  return {{"trial", r.trial},       {"location", r.location},   {"x", r.x},
          {"y", r.y},               {"request", r.request},     {"outcome", r.outcome},
          {"success", r.success},   {"score", r.score},         {"noise", r.noise},
          {"threshold", r.threshold}, {"logged", r.logged},     {"store_size", r.storeSize},
          {"failed", r.failed},     {"enabled", r.enabled},     {"goal", r.goal},
          {"perturbation", r.perturbation}, {"planning_input", r.planningInput},
          {"perturbations_ended", r.perturbationsEnded}, {"probe", r.probe},
          {"failure", r.simulation.failure}, {"fallback_reason", r.simulation.fallbackReason}};
}

learning::TrialRecord recordOf(const json& j) {
  learning::TrialRecord r;
  j.at("trial").get_to(r.trial);
  j.at("location").get_to(r.location);
  j.at("x").get_to(r.x);
  j.at("y").get_to(r.y);
  j.at("request").get_to(r.request);
  j.at("outcome").get_to(r.outcome);
  j.at("success").get_to(r.success);
  j.at("score").get_to(r.score);
  j.at("noise").get_to(r.noise);
  j.at("threshold").get_to(r.threshold);
  j.at("logged").get_to(r.logged);
  j.at("store_size").get_to(r.storeSize);
  j.at("failed").get_to(r.failed);
  j.at("enabled").get_to(r.enabled);
  j.at("goal").get_to(r.goal);
  j.at("perturbation").get_to(r.perturbation);
  j.at("planning_input").get_to(r.planningInput);
  j.at("perturbations_ended").get_to(r.perturbationsEnded);
  j.at("probe").get_to(r.probe);
  j.at("failure").get_to(r.simulation.failure);
  j.at("fallback_reason").get_to(r.simulation.fallbackReason);
  return r;
}

}  // namespace

fs::path stageCheckpointPath(const fs::path& dir, learning::Stage stage) {
  return dir / (std::string("checkpoint_") + learning::toString(stage) + ".json");
}

int exploredTrials(const StageCheckpoint& c) {
  switch (c.run.stage) {
    case learning::Stage::Reach: return c.model.reach ? c.model.reach->trial : 0;
    case learning::Stage::Simple: return c.model.simple ? c.model.simple->trial : 0;
    case learning::Stage::Causative: return c.model.causative ? c.model.causative->trial : 0;
  }
  return 0;
}

std::string stageCheckpointText(const StageCheckpoint& c) {
  std::ostringstream model;
  learning::writeModelFile(model, c.model);
  json records = json::array();
  for (const learning::TrialRecord& r : c.run.curve) records.push_back(recordJson(r));
  const json j = {{"stage", learning::toString(c.run.stage)},
                  {"explored", exploredTrials(c)},
                  {"simulated_trials", c.run.simulatedTrials},
                  {"failed_trials", c.run.failedTrials},
                  {"fallback_trials", c.run.fallbackTrials},
                  {"wall_s", c.run.wallSeconds},
                  {"records", records},
                  {"model", model.str()}};
  return j.dump() + "\n";
}

StageCheckpoint readStageCheckpoint(const fs::path& file) {
  const std::string where = "--resume: " + file.string();
  std::ifstream in(file);
  if (!in) throw BadInput(where + ": cannot be read");
  StageCheckpoint c;
  try {
    const json j = json::parse(in);
    const std::optional<learning::Stage> stage = learning::parseStage(j.at("stage").get<std::string>());
    if (!stage) throw BadInput(where + ": unknown stage '" + j.at("stage").get<std::string>() + "'");
    c.run.stage = *stage;
    j.at("simulated_trials").get_to(c.run.simulatedTrials);
    j.at("failed_trials").get_to(c.run.failedTrials);
    j.at("fallback_trials").get_to(c.run.fallbackTrials);
    j.at("wall_s").get_to(c.run.wallSeconds);
    for (const json& r : j.at("records")) c.run.curve.push_back(recordOf(r));
    std::istringstream model(j.at("model").get<std::string>());
    c.model = learning::readModelFile(model);
    if (exploredTrials(c) != j.at("explored").get<int>())
      throw BadInput(where + ": 'explored' disagrees with the trainer state it holds");
  } catch (const BadInput&) {
    throw;
  } catch (const std::exception& e) {
    throw BadInput(where + ": " + e.what());
  }
  return c;
}

json readStoppedRunRequest(const fs::path& staging, const std::optional<std::uint64_t>& seed,
                           const std::optional<std::string>& config) {
  const fs::path file = staging / "run_request.json";
  json j;
  try {
    std::ifstream in(file);
    j = json::parse(in);
    j.at("seed").get<std::uint64_t>();
    j.at("config").get<std::string>();
  } catch (const std::exception& e) {
    throw BadInput("--resume: " + file.string() + ": " + e.what());
  }
  const std::string version = j.value("version", "");
  if (version != kVersion)
    throw BadInput("--resume: '" + staging.string() + "' was started by causact " + version +
                   ", this is " + kVersion + ": finish it with that build, or start again");
  const std::uint64_t stoppedSeed = j.at("seed").get<std::uint64_t>();
  if (seed && *seed != stoppedSeed)
    throw BadInput("--seed: the stopped run has seed " + std::to_string(stoppedSeed) + ", not " +
                   std::to_string(*seed));
  const fs::path stoppedConfig = staging / "config.json";
  if (config && learnerConfigJson(resolveLearnerConfig(*config)) !=
                    learnerConfigJson(resolveLearnerConfig(stoppedConfig.string())))
    throw BadInput("--config: '" + *config + "' is not the configuration of the stopped run (" +
                   stoppedConfig.string() + ")");
  return j;
}

}  // namespace causact
