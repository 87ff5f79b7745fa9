// Running one developmental stage's training in the full world (Algorithms 1–3), shared by
// `causact train` and `causact curriculum`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "learning/learner_config.h"
#include "learning/model_file.h"
#include "learning/stage_world.h"
#include "learning/trial_record.h"

namespace causact {

/// The stages in curriculum order.
inline const std::vector<std::string>& stageNames() {
  static const std::vector<std::string> names{"reach", "simple", "causative"};
  return names;
}

/// What one stage's training produced.
struct StageRun {
  std::string stage;
  std::vector<learning::TrialRecord> curve;  ///< one record per training trial
  double wallSeconds = 0;
  int simulatedTrials = 0;
  int failedTrials = 0;
  int fallbackTrials = 0;  ///< whose record the fallback integrator made (IntegratorSettings)
};

/// Throws unless every jittered placement `stage` may train at stays in the reachable region
/// (requireJitteredPlacementsInside with the stage's placementJitter; reach has none).
/// Commands call it before writing anything.
/// @throws BadInput naming the location and the config key.
void requireStagePlacementsInside(const std::string& stage, const learning::LearnerConfig& config,
                                  const std::vector<learning::Location>& seen);

/// Trains `stage` ("reach", "simple" or "causative") with `config` and `seed`, reading the
/// earlier stages from `model` and storing the new trainer state into it. Simple and
/// causative train at `seen`. `threads` worlds run each batch of trials side by side (the
/// records do not depend on it). One training call; prints progress to stderr after every
/// 100 exploration trials.
/// @throws BadInput if an earlier stage is missing from `model` or `seen` is empty.
StageRun trainStage(const std::string& stage, const learning::LearnerConfig& config,
                    std::uint64_t seed, const std::vector<learning::Location>& seen,
                    learning::ModelFile& model, int threads = 1);

}  // namespace causact
