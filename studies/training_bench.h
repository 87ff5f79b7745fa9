// `causact bench --training-trials N`: throughput of the stage trainers in the full world.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "learning/reach_trainer.h"

namespace causact {

/// The reach network of `modelsDir`'s model.causact; nullopt when `modelsDir` is empty.
/// @throws BadInput if the directory or its model is unreadable or holds no reach network.
std::optional<learning::ReachNetwork> loadBenchReach(const std::string& modelsDir);

/// Runs the first `trials` training trials of each stage on the default configuration
/// (seed 1): reach from a fresh network, and simple from `reach` when given (else simple is
/// skipped, since its trials depend on a trained reach). Returns {stage: {trials, wall_s,
/// trials_per_s, success_rate}}. The early trials of a schedule run at high noise, so this
/// measures the trainer's throughput at the start of a stage; a whole stage's figure is in
/// its run.json.
nlohmann::json runTrainingBench(int trials, const std::optional<learning::ReachNetwork>& reach);

}  // namespace causact
