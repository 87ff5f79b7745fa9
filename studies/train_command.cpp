#include "studies/train_command.h"

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "studies/cli_errors.h"
#include "studies/cli_options.h"
#include "studies/output_files.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "causact/version.h"
#include "learning/learner_config.h"
#include "learning/model_file.h"
#include "learning/trial_record.h"
#include "studies/cli_errors.h"
#include "studies/learner_config_json.h"
#include "studies/locations.h"
#include "studies/model_description.h"
#include "studies/output_files.h"
#include "studies/stage_checkpoint.h"
#include "studies/stage_training.h"
#include "studies/staged_directory.h"
#include "studies/stop_request.h"

namespace causact {

namespace fs = std::filesystem;
using nlohmann::json;

void requireSameWorld(const std::string& dir) {
  const fs::path record = fs::path(dir) / "world.json";
  if (!fs::exists(record))
    throw BadInput("--models: '" + dir + "' has no world.json: it was written before causact " +
                   "recorded the world a model is trained in, so it may belong to another body; " +
                   "retrain it");
  json world;
  try {
    std::ifstream in(record);
    world = json::parse(in);
  } catch (const std::exception& e) {
    throw BadInput("--models: " + record.string() + ": " + e.what());
  }
  if (!world.contains("world_revision") || !world["world_revision"].is_number_integer())
    throw BadInput("--models: " + record.string() + ": no integer 'world_revision'");
  const int revision = world["world_revision"].get<int>();
  if (revision != kWorldRevision)
    throw BadInput("--models: '" + dir + "' was trained in world revision " +
                   std::to_string(revision) + ", this build simulates revision " +
                   std::to_string(kWorldRevision) + " (control/world.h lists the changes); retrain it");
}

std::string worldRecordText() {
  return describeModel(WorldParameters{}, Camera{}, TableWorkspace{}).dump(2) + "\n";
}

learning::LearnerConfig loadModelConfig(const std::string& dir) {
  const fs::path config = fs::path(dir) / "config.json";
  return fs::exists(config) ? resolveLearnerConfig(config.string())
                            : learning::makeDefaultLearnerConfig();
}

learning::ModelFile loadModelDirectory(const std::string& dir) {
  const fs::path in = fs::path(dir) / "model.causact";
  if (!fs::exists(in)) throw BadInput("--models: '" + in.string() + "' does not exist");
  requireSameWorld(dir);
  try {
    return learning::loadModelFile(in.string());
  } catch (const std::exception& e) {
    throw BadInput("--models: " + in.string() + ": " + e.what());
  }
}

json stageRunJson(const StageRun& run) {
  const std::size_t n = run.curve.size();
  return {{"trials", n},
          {"simulated_trials", run.simulatedTrials},
          {"failed_trials", run.failedTrials},
          {"fallback_trials", run.fallbackTrials},
          {"success_rate_last_quarter", learning::calcSuccessRate(run.curve, n * 3 / 4, n)},
          {"wall_s", run.wallSeconds},
          {"trials_per_s", run.wallSeconds > 0 ? run.simulatedTrials / run.wallSeconds : 0.0}};
}

std::string learningCurveCsv(const StageRun& run) {
  std::ostringstream text;
  learning::writeLearningCurveCsv(text, run.curve);
  return text.str();
}

std::string modelFileText(const learning::ModelFile& model) {
  std::ostringstream text;
  learning::writeModelFile(text, model);
  return text.str();
}

void runTrain(const TrainRequest& request) {
  const bool resuming = !request.resume.empty();
  if (resuming && !request.out.empty()) throw BadInput("--out: give --out or --resume, not both");
  if (!resuming && request.out.empty()) throw BadInput("--out: a directory is required");
  std::optional<StagedDirectory> out;
  TrainRequest r = request;
  if (resuming) {
    out.emplace(StagedDirectory::resume(request.resume));
    const json j = readStoppedRunRequest(
        out->path(), request.seedGiven ? std::optional<std::uint64_t>(request.seed) : std::nullopt,
        request.configGiven ? std::optional<std::string>(request.config) : std::nullopt);
    if (j.value("stage", "") != learning::toString(request.stage))
      throw BadInput("--resume: the stopped run trained " + j.value("stage", std::string("?")) +
                     ", not " + learning::toString(request.stage));
    r.seed = j.at("seed").get<std::uint64_t>();
    r.config = j.at("config").get<std::string>();
    r.models = j.value("models", "");
    r.out = j.value("out", "");
  }
  const learning::LearnerConfig config =
      resolveLearnerConfig(resuming ? (out->path() / "config.json").string() : r.config);
  const std::vector<NamedLocation> locations =
      resuming ? readLocationsCsv((out->path() / "locations.csv").string())
               : r.locations.empty() ? defaultLocations() : readLocationsCsv(r.locations);
  const std::vector<learning::Location> seen = locationsInSet(locations, "seen");
  for (const std::string& w : likelySetNameTypos(locations)) std::cerr << "warning: " << w << "\n";
  learning::ModelFile model;
  const std::string stage = learning::toString(r.stage);
  if (r.stage == learning::Stage::Reach && !r.models.empty())
    throw BadInput("--models: train reach starts from nothing; it takes no model directory");
  if (r.stage != learning::Stage::Reach) {
    if (r.models.empty())
      throw BadInput("--models: train " + stage + " needs the directory of the earlier stages");
    model = loadModelDirectory(r.models);
    if (!model.reach) throw BadInput("--models: '" + r.models + "' holds no reach network");
  }
  requireStagePlacementsInside(r.stage, config, seen);
  if (r.checkpointEvery < 1) throw BadInput("--checkpoint-every: must be at least 1");
  if (!resuming) out.emplace(r.out);  // checked and made before the stage trains

  auto put = [&](const std::string& name, const std::string& text) {
    writeFileAtomically((out->path() / name).string(), text);
  };
  if (!resuming) {
    put("config.json", learnerConfigJson(config).dump(2) + "\n");
    put("locations.csv", locationsCsv(locations));
    put("run_request.json", json{{"version", kVersion},
                                 {"stage", stage},
                                 {"config", r.config},
                                 {"seed", r.seed},
                                 {"models", r.models},
                                 {"out", r.out}}
                                    .dump(2) +
                                "\n");
  }
  const fs::path checkpointFile = stageCheckpointPath(out->path(), r.stage);
  std::optional<StageCheckpoint> checkpoint;
  if (resuming && fs::exists(checkpointFile)) checkpoint = readStageCheckpoint(checkpointFile);
  StageResume resume;
  resume.from = checkpoint ? &*checkpoint : nullptr;
  resume.every = r.checkpointEvery;
  resume.save = [&](const StageCheckpoint& c) {
    writeFileAtomically(checkpointFile.string(), stageCheckpointText(c));
  };
  installStopHandlers();
  StageRun run;
  try {
    run = trainStage(r.stage, config, r.seed, seen, model, r.threads, resume);
  } catch (const StopRequested& e) {
    out->keep();
    throw StopRequested(std::string(e.what()) + "; the run is in " + out->path().string() +
                        "; resume it with: causact train " + stage + " --resume " +
                        (resuming ? request.resume : r.out));
  }

  put("model.causact", modelFileText(model));
  put("world.json", worldRecordText());
  put("learning_" + stage + ".csv", learningCurveCsv(run));
  json info = stageRunJson(run);
  info.update({{"version", kVersion},
               {"command", "train"},
               {"stage", stage},
               {"seed", r.seed},
               {"threads", r.threads},
               {"config", r.config},
               {"resumed", resuming},
               {"models_from", r.models.empty() ? json(nullptr) : json(r.models)}});
  put("run.json", info.dump(2) + "\n");
  fs::remove(checkpointFile);
  fs::remove(out->path() / "run_request.json");
  out->commit();
  std::cout << "trained " << stage << ": " << run.curve.size() << " trials in "
            << run.wallSeconds << " s, success " << info["success_rate_last_quarter"].get<double>()
            << " over the last quarter\n"
            << "wrote " << (resuming ? request.resume : r.out) << "\n";
}

void addTrainCommand(CLI::App& app) {
  auto r = std::make_shared<TrainRequest>();
  CLI::App* cmd = app.add_subcommand(
      "train", "Train a developmental stage: reach, simple or causative (Algorithms 1-3)");
  std::vector<std::string> stageNames;
  for (learning::Stage s : learning::kStages) stageNames.push_back(learning::toString(s));
  cmd->add_option_function<std::string>(
         "stage", [r](const std::string& s) { r->stage = *learning::parseStage(s); },
         "reach, simple or causative")
      ->required()
      ->check(CLI::IsMember(stageNames));
  cmd->add_option("--out", r->out, "Directory to create for the model and learning curve");
  addResumeOptions(*cmd, r->resume, r->checkpointEvery);
  cmd->add_option("--models", r->models,
                  "Directory with the earlier stages' model (for simple and causative)");
  cmd->add_option("--config", r->config, "default, smoke, paper, or a JSON file {\"preset\": ..., overrides}")
      ->capture_default_str();
  cmd->add_option("--locations", r->locations, "Locations CSV name,x,y,set (default: built-in)");
  addSeedOption(*cmd, r->seed, "Random seed");
  cmd->add_option("--threads", r->threads,
                  "Worlds running each batch of trials (results do not depend on it)")
      ->capture_default_str();
  cmd->callback([r, cmd] {
    r->seedGiven = cmd->count("--seed") > 0;
    r->configGiven = cmd->count("--config") > 0;
    runTrain(*r);
  });
}

}  // namespace causact
