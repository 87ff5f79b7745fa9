// `causact bench --training-trials N`: throughput of the stage trainers in the full world.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "learning/model_file.h"

namespace causact {

/// The model in `modelsDir`; nullopt when `modelsDir` is empty.
/// @throws BadInput if the directory or its model is unreadable or holds no reach network.
std::optional<learning::ModelFile> loadBenchModels(const std::string& modelsDir);

/// Runs the first `trials` training trials of each stage with trainStage on the default
/// configuration (seed 1, one world): reach from a fresh network, and simple from the reach
/// network of `models` when given (else simple is skipped, since its trials depend on a
/// trained reach). Returns {stage: stageRunJson}. The early trials of a schedule run at high
/// noise, so this measures the trainer's throughput at the start of a stage; a whole
/// stage's figure is in its run.json.
nlohmann::json runTrainingBench(int trials, const std::optional<learning::ModelFile>& models);

}  // namespace causact
