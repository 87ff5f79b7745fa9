#include "studies/curriculum_command.h"

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "studies/cli_errors.h"
#include "studies/cli_options.h"
#include "studies/output_files.h"
#include "studies/plot_scripts.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "causact/version.h"
#include "studies/cli_errors.h"
#include "studies/learner_config_json.h"
#include "studies/locations.h"
#include "studies/model_evaluation.h"
#include "studies/output_files.h"
#include "studies/stage_checkpoint.h"
#include "studies/stage_training.h"
#include "studies/staged_directory.h"
#include "studies/stop_request.h"
#include "studies/train_command.h"

namespace causact {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// The paper's Figure 7 [fraction].
json paperFigure7() {
  return {{"simple", {{"seen", 0.8625}, {"unseen", 0.812}}},
          {"causative", {{"seen", 0.867}, {"unseen", 0.838}}}};
}

std::vector<std::string> stageNames(const std::vector<learning::Stage>& stages) {
  std::vector<std::string> names;
  for (learning::Stage s : stages) names.push_back(learning::toString(s));
  return names;
}

std::string percent(const json& v) {
  if (!v.is_number()) return "    -";
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << std::setw(5) << 100 * v.get<double>();
  return s.str();
}

std::string resultsTable(const json& summary) {
  const json paper = paperFigure7();
  std::ostringstream t;
  t << "stage        seen %  unseen %   paper seen %  paper unseen %   p(seen>unseen)\n";
  for (learning::Stage st : learning::kStages) {
    const std::string stage = learning::toString(st);
    if (!summary.contains(stage)) continue;
    const json& s = summary[stage];
    const json none;
    const json& p = paper.contains(stage) ? paper[stage] : none;
    const json pv = summary["p_values"][stage + "_seen_gt_unseen"];
    t << std::left << std::setw(12) << stage << std::right << "  " << percent(s.value("seen", json()))
      << "     " << percent(s.value("unseen", json())) << "          "
      << percent(p.is_object() ? p["seen"] : json()) << "           "
      << percent(p.is_object() ? p["unseen"] : json()) << "   "
      << (pv.is_number() ? std::to_string(pv.get<double>()) : std::string("-")) << "\n";
    for (const char* key : {"per_program", "per_object"})
      if (s.contains(key))
        for (const auto& [name, r] : s[key].items())
          t << "  " << std::left << std::setw(10) << name << std::right << "  "
            << percent(r.value("seen", json())) << "     " << percent(r.value("unseen", json()))
            << "\n";
  }
  const json pv = summary["p_values"]["simple_vs_causative"];
  if (pv.is_number()) t << "simple vs causative (two-sided): p = " << pv.get<double>() << "\n";
  if (summary.contains("reach") && summary["reach"].contains("plain_reach_rich")) {
    const json& any = summary["reach"]["plain_reach_rich"]["any"];
    t << "plain reaches that grasped, slapped or punched (should be near 0): seen "
      << percent(any.value("seen", json())) << " %, unseen " << percent(any.value("unseen", json()))
      << " %\n";
  }
  return t.str();
}

/// Draws figure7.png from summary.json with the plotting script; "" on success, else why not.
std::string drawFigure(const fs::path& summary, const fs::path& png) {
  return runPlotScript("figure7.py", {summary.string(), png.string()});
}

}  // namespace

namespace {

/// The request a run was started with, kept beside its files so that `--resume` continues it.
json runRequestJson(const CurriculumRequest& r, const std::vector<learning::Stage>& stages) {
  return {{"version", kVersion}, {"config", r.config},   {"seed", r.seed},
          {"trials", r.trials},  {"stages", stageNames(stages)},
          {"models", r.models},  {"out", r.out}};
}

/// `request` with the stopped run's request in `staging` (seed, configuration, stages,
/// trials, models), after readStoppedRunRequest's checks.
CurriculumRequest resumedRequest(const CurriculumRequest& request, const fs::path& staging) {
  const json j = readStoppedRunRequest(
      staging, request.seedGiven ? std::optional<std::uint64_t>(request.seed) : std::nullopt,
      request.configGiven ? std::optional<std::string>(request.config) : std::nullopt);
  CurriculumRequest r = request;
  try {
    r.seed = j.at("seed").get<std::uint64_t>();
    r.config = j.at("config").get<std::string>();
    r.trials = j.at("trials").get<int>();
    r.models = j.at("models").get<std::string>();
    r.out = j.at("out").get<std::string>();
    r.stages.clear();
    for (const json& name : j.at("stages")) {
      const std::optional<learning::Stage> stage = learning::parseStage(name.get<std::string>());
      if (!stage) throw std::runtime_error("unknown stage " + name.dump());
      r.stages.push_back(*stage);
    }
  } catch (const std::exception& e) {
    throw BadInput("--resume: " + (staging / "run_request.json").string() + ": " + e.what());
  }
  return r;
}

}  // namespace

void runCurriculum(const CurriculumRequest& request) {
  const bool resuming = !request.resume.empty();
  if (resuming && !request.out.empty()) throw BadInput("--out: give --out or --resume, not both");
  if (!resuming && request.out.empty()) throw BadInput("--out: a directory is required");
  if (request.checkpointEvery < 1) throw BadInput("--checkpoint-every: must be at least 1");
  std::optional<StagedDirectory> staged;
  if (resuming) staged.emplace(StagedDirectory::resume(request.resume));
  const CurriculumRequest r = resuming ? resumedRequest(request, staged->path()) : request;
  // a resumed run reads its configuration and locations from its own files
  const learning::LearnerConfig config =
      resolveLearnerConfig(resuming ? (staged->path() / "config.json").string() : r.config);
  const std::vector<NamedLocation> locations =
      resuming ? readLocationsCsv((staged->path() / "locations.csv").string())
               : r.locations.empty() ? defaultLocations() : readLocationsCsv(r.locations);
  const std::vector<learning::Location> seen = locationsInSet(locations, "seen");
  for (const std::string& w : likelySetNameTypos(locations)) std::cerr << "warning: " << w << "\n";
  using learning::Stage;
  std::vector<Stage> stages =
      r.stages.empty() ? std::vector<Stage>(learning::kStages.begin(), learning::kStages.end())
                       : r.stages;
  std::sort(stages.begin(), stages.end());  // curriculum order
  stages.erase(std::unique(stages.begin(), stages.end()), stages.end());
  learning::ModelFile model;
  if (!r.models.empty()) model = loadModelDirectory(r.models);
  if (stages.front() != Stage::Reach && !model.reach)
    throw BadInput("--stages: without reach, --models must hold a trained reach network");
  if ((stages.size() > 1 || stages.front() != Stage::Reach) && seen.empty())
    throw BadInput("--locations: no location in set 'seen' to train on");
  for (Stage stage : stages) requireStagePlacementsInside(stage, config, seen);
  if (r.threads < 1 || r.threads > 64) throw BadInput("--threads: must lie in [1, 64]");
  if (r.trials < 1 || r.trials > 1000) throw BadInput("--trials: must lie in [1, 1000]");
  if (!resuming) staged.emplace(r.out);  // checked and made before the first stage trains

  const fs::path out = staged->path(), models = out / "models";
  fs::create_directories(models);
  auto put = [&](const fs::path& file, const std::string& text) {
    writeFileAtomically(file.string(), text);
  };
  const std::string configText = learnerConfigJson(config).dump(2) + "\n";
  if (!resuming) {
    put(out / "config.json", configText);
    put(out / "locations.csv", locationsCsv(locations));
    put(out / "run_request.json", runRequestJson(r, stages).dump(2) + "\n");
  }
  put(models / "config.json", configText);
  put(models / "locations.csv", locationsCsv(locations));
  put(models / "world.json", worldRecordText());
  // each stage's checkpoint, if the stopped run left one
  std::map<Stage, StageCheckpoint> checkpoints;
  if (resuming)
    for (Stage stage : stages)
      if (fs::exists(stageCheckpointPath(out, stage)))
        checkpoints[stage] = readStageCheckpoint(stageCheckpointPath(out, stage));
  auto resumeOf = [&](Stage stage) {
    StageResume resume;
    if (checkpoints.count(stage)) resume.from = &checkpoints.at(stage);
    resume.every = r.checkpointEvery;
    resume.save = [&put, &out, stage](const StageCheckpoint& c) {
      put(stageCheckpointPath(out, stage), stageCheckpointText(c));
    };
    return resume;
  };
  installStopHandlers();

  // every stage the model will hold is evaluated: those trained here and those it was given
  std::vector<Stage> evaluated;
  const std::vector<Stage> given = trainedStages(model);
  for (Stage stage : learning::kStages)
    if (std::find(stages.begin(), stages.end(), stage) != stages.end() ||
        std::find(given.begin(), given.end(), stage) != given.end())
      evaluated.push_back(stage);
  EvaluationOptions options;
  options.trials = r.trials;
  options.seed = r.seed;
  options.threads = r.threads;
  options.setFromConfig(config);
  // planned in full now, run stage by stage as each is ready: the same trials and results as
  // evaluating the finished model
  EvaluationRun evaluation(evaluated, locations, options);
  std::mutex evaluationLock;
  std::vector<Stage> evaluationStarted;
  json evaluationWalls = json::object();
  auto evaluate = [&](Stage stage, const learning::ModelFile& holding) {
    {
      std::lock_guard<std::mutex> hold(evaluationLock);
      if (std::find(evaluationStarted.begin(), evaluationStarted.end(), stage) !=
          evaluationStarted.end())
        return;
      evaluationStarted.push_back(stage);
      std::ostringstream line;  // one write: training progress may be printed meanwhile
      line << "evaluating " << learning::toString(stage) << " at " << locations.size() << " locations on "
           << r.threads << " thread(s)\n";
      std::cerr << line.str() << std::flush;
    }
    const double wall = evaluation.runStage(stage, holding);
    std::lock_guard<std::mutex> hold(evaluationLock);
    evaluationWalls[learning::toString(stage)] = wall;
  };

  const auto t0 = std::chrono::steady_clock::now();
  json timings = json::object();
  auto trainingEnded = t0;  // when the last stage to end did (evaluations may run after it)
  auto record = [&](const StageRun& run, const learning::ModelFile& trained) {
    trainingEnded = std::max(trainingEnded, std::chrono::steady_clock::now());
    const std::string stage = learning::toString(run.stage);
    put(out / ("learning_" + stage + ".csv"), learningCurveCsv(run));
    put(models / "model.causact", modelFileText(trained));  // checkpoint after every stage
    timings[stage] = stageRunJson(run);
  };
  // the stages after reach read only its network: they train side by side, with the same
  // records and networks as one after another; as each ends, it (and reach) is evaluated on
  // its thread while the other trains on
  std::vector<Stage> sideBySide;
  for (Stage stage : stages)
    if (learning::readsOnlyTheReachNetwork(stage)) sideBySide.push_back(stage);
  const std::string resumeHint =
      "; resume it with: causact curriculum --resume " + (resuming ? request.resume : r.out);
  try {
    if (stages.front() == Stage::Reach) {
      const StageRun run =
          trainStage(Stage::Reach, config, r.seed, seen, model, r.threads, resumeOf(Stage::Reach));
      record(run, model);
    }
    if (sideBySide.size() == 1) {
      const StageRun run = trainStage(sideBySide.front(), config, r.seed, seen, model, r.threads,
                                      resumeOf(sideBySide.front()));
      record(run, model);
    } else if (sideBySide.size() > 1) {
      trainStagesSideBySide(sideBySide, config, r.seed, seen, model, r.threads, record,
                            [&](Stage stage, const learning::ModelFile& holding) {
                              evaluate(Stage::Reach, holding);
                              evaluate(stage, holding);
                            },
                            resumeOf);
      timings["side_by_side"] = stageNames(sideBySide);
    }
  } catch (const StopRequested& e) {
    staged->keep();
    throw StopRequested(std::string(e.what()) + "; the run is in " + out.string() + resumeHint);
  }
  for (Stage stage : evaluation.stages()) evaluate(stage, model);  // those left
  Evaluation e = evaluation.finish();
  const double tail =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - trainingEnded).count();
  e.summary["paper_figure7"] = paperFigure7();
  put(out / "evaluation.csv", e.csv);
  put(out / "summary.json", e.summary.dump(2) + "\n");
  const std::string figureProblem = drawFigure(out / "summary.json", out / "figure7.png");
  if (!figureProblem.empty()) std::cerr << "warning: figure7.png not drawn: " << figureProblem << "\n";

  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // wall_s: what the evaluation added after the last stage to end was trained; per stage:
  // each stage's own evaluation time (side by side, reach's and the first stage's run while
  // the other trains)
  timings["evaluation"] = {{"wall_s", tail},
                           {"stages_wall_s", evaluationWalls},
                           {"threads", r.threads},
                           {"simulated_trials", e.summary["simulated_trials"]},
                           {"failed_trials", e.summary["failed_trials"]},
                           {"fallback_trials", e.summary["fallback_trials"]}};
  const json run = {{"version", kVersion},
                    {"command", "curriculum"},
                    {"seed", r.seed},
                    {"config", r.config},
                    {"stages", stageNames(stages)},
                    {"models_from", r.models.empty() ? json(nullptr) : json(r.models)},
                    {"resumed", resuming},
                    {"timings", timings},
                    {"figure", figureProblem.empty() ? json("figure7.png") : json(nullptr)},
                    {"wall_s", total}};
  put(out / "run.json", run.dump(2) + "\n");
  // a finished run needs neither its checkpoints nor its request (run.json says it all)
  for (Stage stage : stages) fs::remove(stageCheckpointPath(out, stage));
  fs::remove(out / "run_request.json");
  staged->commit();
  std::cout << resultsTable(e.summary) << "curriculum: " << std::fixed << std::setprecision(1)
            << total << " s in all";
  for (Stage stage : stages)
    std::cout << ", " << learning::toString(stage) << " "
              << timings[learning::toString(stage)]["wall_s"].get<double>() << " s";
  if (timings.contains("side_by_side")) std::cout << " (side by side)";
  std::cout << ", evaluation " << tail << " s after training\nwrote " << r.out << "\n";
}

void addCurriculumCommand(CLI::App& app) {
  auto r = std::make_shared<CurriculumRequest>();
  CLI::App* cmd = app.add_subcommand(
      "curriculum",
      "Train reach, then simple and causative side by side, evaluate them, draw Figure 7 (the main "
      "job)");
  cmd->add_option("--out", r->out, "Directory to create");
  addResumeOptions(*cmd, r->resume, r->checkpointEvery);
  cmd->add_option("--config", r->config, "Learner configuration: default, smoke, paper, or a JSON file")
      ->capture_default_str();
  addSeedOption(*cmd, r->seed, "Random seed");
  cmd->add_option("--threads", r->threads,
                  "Worlds per training stage and evaluation threads (results do not depend on it)")
      ->capture_default_str();
  cmd->add_option("--trials", r->trials, "Evaluation trials per cell")->capture_default_str();
  addStageList(*cmd, "--stages", r->stages,
               "Comma-separated subset of reach,simple,causative (default: all)");
  cmd->add_option("--models", r->models, "Start from the stages in this model directory");
  cmd->add_option("--locations", r->locations, "Locations CSV name,x,y,set (default: built-in)");
  cmd->callback([r, cmd] {
    r->seedGiven = cmd->count("--seed") > 0;
    r->configGiven = cmd->count("--config") > 0;
    runCurriculum(*r);
  });
}

}  // namespace causact
