#include "studies/training_bench.h"

#include <chrono>

#include "learning/learner_config.h"
#include "learning/reach_trainer.h"
#include "learning/simple_trainer.h"
#include "studies/cli_errors.h"
#include "studies/locations.h"
#include "studies/simulated_stage_world.h"
#include "studies/train_command.h"

namespace causact {

using nlohmann::json;

namespace {

json timing(const std::vector<learning::TrialRecord>& curve, double wall) {
  return {{"trials", curve.size()},
          {"wall_s", wall},
          {"trials_per_s", curve.size() / wall},
          {"success_rate", learning::calcSuccessRate(curve, 0, curve.size())}};
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::optional<learning::ReachNetwork> loadBenchReach(const std::string& modelsDir) {
  if (modelsDir.empty()) return std::nullopt;
  const learning::ModelFile m = loadModelDirectory(modelsDir);
  if (!m.reach) throw BadInput("--models: '" + modelsDir + "' holds no reach network");
  return m.reach->network;
}

json runTrainingBench(int trials, const std::optional<learning::ReachNetwork>& reach) {
  const learning::LearnerConfig config = learning::makeDefaultLearnerConfig();
  json out = json::object();
  SimulatedStageWorld world{TrialSpec{}};
  {
    learning::ReachTrainerState s = learning::makeReachTrainerState(config.reach, 1);
    const auto t0 = std::chrono::steady_clock::now();
    const auto curve = learning::trainReach(config.reach, s, world, trials);
    out["reach"] = timing(curve, secondsSince(t0));
  }
  if (reach) {
    const auto seen = locationsInSet(defaultLocations(), "seen");
    learning::SimpleTrainerState s = learning::makeSimpleTrainerState(config.simple, 1);
    const auto t0 = std::chrono::steady_clock::now();
    const auto curve = learning::trainSimple(config.simple, s, *reach, world, seen, trials);
    out["simple"] = timing(curve, secondsSince(t0));
  }
  return out;
}

}  // namespace causact
