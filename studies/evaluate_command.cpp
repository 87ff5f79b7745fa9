#include "studies/evaluate_command.h"

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "studies/cli_errors.h"
#include "studies/cli_options.h"
#include "studies/output_files.h"
#include "studies/staged_directory.h"

#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "studies/cli_errors.h"
#include "studies/learner_config_json.h"
#include "studies/locations.h"
#include "studies/model_evaluation.h"
#include "studies/output_files.h"
#include "studies/staged_directory.h"
#include "studies/train_command.h"

namespace causact {

namespace fs = std::filesystem;

void runEvaluate(const EvaluateRequest& req) {
  if (req.models.empty()) throw BadInput("--models: a model directory is required");
  const learning::ModelFile model = loadModelDirectory(req.models);
  const std::vector<NamedLocation> locations = readEvaluationLocations(req.locations, req.models);
  StagedDirectory out(req.out);  // checked and made before the trials run

  EvaluationOptions options;
  options.trials = req.trials;
  options.seed = req.seed;
  options.threads = req.threads;
  options.stages = req.stages;
  // the objects and trial settings the models were trained with, from the directory's
  // configuration when it has one
  const fs::path config = fs::path(req.models) / "config.json";
  if (fs::exists(config)) options.setFromConfig(resolveLearnerConfig(config.string()));
  Evaluation e = evaluateModel(model, locations, options);
  e.summary["models"] = req.models;

  auto put = [&](const std::string& name, const std::string& text) {
    writeFileAtomically((out.path() / name).string(), text);
  };
  put("evaluation.csv", e.csv);
  put("summary.json", e.summary.dump(2) + "\n");
  put("locations.csv", locationsCsv(locations));
  out.commit();
  std::cout << e.summary.dump(2) << "\n";
}

void addEvaluateCommand(CLI::App& app) {
  auto r = std::make_shared<EvaluateRequest>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate", "Evaluate trained stages at the seen and unseen locations (summary.json, evaluation.csv)");
  cmd->add_option("--models", r->models, "Directory with model.causact")->required();
  cmd->add_option("--out", r->out, "Directory to create")->required();
  cmd->add_option("--locations", r->locations, "Locations CSV name,x,y,set");
  cmd->add_option("--trials", r->trials, "Trials per cell")->capture_default_str();
  addSeedOption(*cmd, r->seed, "Seed of the location jitter");
  cmd->add_option("--threads", r->threads, "Parallel workers (results do not depend on it)")
      ->capture_default_str();
  addStageList(*cmd, "--stages", r->stages,
               "Comma-separated: reach,simple,causative (default: all trained)");
  cmd->callback([r] { runEvaluate(*r); });
}

}  // namespace causact
