#include "studies/training_bench.h"

#include "learning/learner_config.h"
#include "studies/cli_errors.h"
#include "studies/locations.h"
#include "studies/stage_training.h"
#include "studies/train_command.h"

namespace causact {

using nlohmann::json;

std::optional<learning::ModelFile> loadBenchModels(const std::string& modelsDir) {
  if (modelsDir.empty()) return std::nullopt;
  learning::ModelFile m = loadModelDirectory(modelsDir);
  if (!m.reach) throw BadInput("--models: '" + modelsDir + "' holds no reach network");
  return m;
}

json runTrainingBench(int trials, const std::optional<learning::ModelFile>& models) {
  learning::LearnerConfig config = learning::makeDefaultLearnerConfig();
  config.reach.trials = config.simple.trials = trials;
  json out = json::object();
  learning::ModelFile fresh;
  out["reach"] = stageRunJson(trainStage(learning::Stage::Reach, config, 1, {}, fresh, 1));
  if (models) {
    learning::ModelFile m;  // the loaded reach only, so the run above does not replace it
    m.reach = models->reach;
    out["simple"] = stageRunJson(
        trainStage(learning::Stage::Simple, config, 1, locationsInSet(defaultLocations(), "seen"), m, 1));
  }
  return out;
}

}  // namespace causact
