// `causact train reach|simple|causative`: one developmental stage (Algorithms 1–3).
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "learning/model_file.h"
#include "studies/stage_training.h"

namespace CLI {
class App;
}

namespace causact {

/// What to train and where to write it.
struct TrainRequest {
  learning::Stage stage = learning::Stage::Reach;
  std::string out;            ///< directory to create (must not hold files)
  std::string resume;         ///< or: the stopped run to finish (its DIR or DIR.incomplete)
  bool seedGiven = false;     ///< --seed was given (a resumed run must have the same)
  bool configGiven = false;   ///< --config was given (a resumed run must have the same)
  int checkpointEvery = 100;  ///< exploration trials between checkpoints
  std::string models;         ///< for simple and causative: directory of the earlier stages
  std::string config = "default";  ///< "default", "smoke", or a JSON file (learner_config_json.h)
  std::string locations;      ///< locations CSV; built-in locations if empty
  std::uint64_t seed = 1;
  int threads = 1;            ///< worlds running each batch of trials (results do not depend on it)
};

/// Trains the stage and writes `out`/model.causact (self-contained: the reach
/// network it was given is included), `out`/world.json (worldRecordText), `out`/learning_<stage>.csv,
/// `out`/locations.csv, `out`/config.json (the resolved learner configuration) and `out`/run.json (stage, seed, config, version,
/// trial and failure counts, wall time).
/// Written under `out`.incomplete and renamed when whole; checkpoints and resumes as
/// runCurriculum does (checkpoint_<stage>.json, run_request.json, `resume`).
/// @throws BadInput for a bad request (nothing is written then).
/// @throws StopRequested after SIGINT or SIGTERM, once the checkpoint is written.
void runTrain(const TrainRequest& request);

/// model.causact of a model directory, after requireSameWorld.
/// @throws BadInput naming the file if it is missing or bad.
learning::ModelFile loadModelDirectory(const std::string& dir);
/// The configuration a model directory was trained with: its config.json, or the default
/// configuration when it has none. @throws BadInput for a malformed config.json.
learning::LearnerConfig loadModelConfig(const std::string& dir);
/// Refuses a model directory trained in another world: its world.json must exist and carry
/// this build's kWorldRevision. @throws BadInput naming the directory and both revisions.
void requireSameWorld(const std::string& dir);
/// world.json of a model directory: describeModel() of the built-in world, with its revision.
std::string worldRecordText();
/// A stage run's counts and timing for run.json.
nlohmann::json stageRunJson(const StageRun& run);
/// The learning-curve CSV text of a stage run.
std::string learningCurveCsv(const StageRun& run);
/// The causact-model text of `model`.
std::string modelFileText(const learning::ModelFile& model);

/// Registers `train` on `app`: its options, and a callback that runs it.
void addTrainCommand(CLI::App& app);

}  // namespace causact
