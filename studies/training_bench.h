// `causact bench --training-trials N`: throughput of the stage trainers in the full world.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace causact {

/// Runs the first `trials` training trials of each stage on the default configuration
/// (seed 1): reach from a fresh network, and simple from the reach network in
/// `modelsDir`'s model.causact when given (else simple is skipped, since its trials depend on
/// a trained reach). Returns {stage: {trials, wall_s, trials_per_s, success_rate}}.
/// The early trials of a schedule run at high noise, so this measures the trainer's
/// throughput at the start of a stage; a whole stage's figure is in its run.json.
/// @throws BadInput if `modelsDir` is given and holds no reach network.
nlohmann::json runTrainingBench(int trials, const std::string& modelsDir);

}  // namespace causact
