// A stage's training as it stood at a batch boundary (docs/outputs.md, "checkpoint_<stage>.json"):
// its trainer state (networks, replay store, schedule clocks, RNG, waiting probes), the
// learning curve so far and the trial counts, so that training resumes with the records and
// networks of a run that was never stopped.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "learning/model_file.h"
#include "learning/stage.h"
#include "studies/stage_training.h"

namespace causact {

struct StageCheckpoint {
  /// The stage's trainer state, and the reach trainer whose network a later stage reads.
  learning::ModelFile model;
  /// The records so far, the simulated, failed and fallback trial counts, and the wall time
  /// spent on them [s]; `run.stage` names the stage.
  StageRun run;
};

/// DIR/checkpoint_<stage>.json.
std::filesystem::path stageCheckpointPath(const std::filesystem::path& dir, learning::Stage stage);

/// The checkpoint as JSON text: {"stage", "explored", "simulated_trials", "failed_trials",
/// "fallback_trials", "wall_s", "records": [...every TrialRecord field...], "model": the
/// causact-model text}. Doubles round-trip exactly.
std::string stageCheckpointText(const StageCheckpoint& checkpoint);

/// Reads a checkpoint written by stageCheckpointText.
/// @throws BadInput naming the file and what is wrong (its model text's checksum included).
StageCheckpoint readStageCheckpoint(const std::filesystem::path& file);

/// Exploration trials the checkpoint's stage has run (its trainer's `trial`).
int exploredTrials(const StageCheckpoint& checkpoint);

/// The request a stopped run kept in `staging`/run_request.json (`version`, `seed`, `config`,
/// …), after checking it against this build and the resume's own flags: refused if another
/// version wrote it, or if `seed` or `config` (when given) differ from the stopped run's
/// (`config` compared as resolved against `staging`/config.json).
/// @throws BadInput naming the flag or the file.
nlohmann::json readStoppedRunRequest(const std::filesystem::path& staging,
                                     const std::optional<std::uint64_t>& seed,
                                     const std::optional<std::string>& config);

}  // namespace causact
