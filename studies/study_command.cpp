#include "studies/study_command.h"

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "causact/version.h"
#include "studies/cli_errors.h"
#include "studies/cli_options.h"
#include "studies/dynamics_study.h"
#include "studies/failure_study.h"
#include "studies/learner_config_json.h"
#include "studies/locations.h"
#include "studies/model_evaluation.h"
#include "studies/output_files.h"
#include "studies/plot_scripts.h"
#include "studies/train_command.h"

namespace causact {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct FailureStudyRequest {
  std::string models;     ///< model directory; default: <from>/models when --from has one
  std::string from;       ///< an evaluation or curriculum directory to reuse
  std::string out;
  std::string locations;  ///< for a fresh evaluation
  int trials = 5;
  std::uint64_t seed = 1;
  int threads = 1;
};

std::string percent(const json& share) {
  if (!share.is_number()) return "    -";
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << std::setw(5) << 100 * share.get<double>();
  return s.str();
}

/// The printed attribution table: per stage, failures, then rescued / broken per counterfactual.
std::string attributionTable(const json& summary) {
  std::ostringstream t;
  t << "stage       failed   ";
  for (const auto& n : summary["counterfactual_order"]) t << std::setw(18) << n.get<std::string>();
  t << "\n            of all    (each: % of failures rescued / % of successes broken)\n";
  for (const auto& [stage, s] : summary["stages"].items()) {
    t << std::left << std::setw(10) << stage << std::right << std::setw(4)
      << s["failures"].get<int>() << "/" << std::setw(4) << std::left << s["trials"].get<int>()
      << std::right;
    for (const auto& n : summary["counterfactual_order"]) {
      const json& c = s["counterfactuals"][n.get<std::string>()];
      t << "    " << percent(c["rescued_share"]) << "/" << percent(c["broken_share"]);
    }
    t << "\n";
  }
  const json& v = summary["all"]["velocity_share"];
  t << "velocity-dependent torque / PID torque (impulses): failed "
    << (v["failed_mean"].is_number() ? std::to_string(v["failed_mean"].get<double>()) : "-")
    << ", successful "
    << (v["successful_mean"].is_number() ? std::to_string(v["successful_mean"].get<double>()) : "-")
    << ", p(failed > successful) "
    << (v["p_failed_gt_successful"].is_number()
            ? std::to_string(v["p_failed_gt_successful"].get<double>())
            : "-")
    << "\n";
  return t.str();
}

void runFailureStudyCommand(FailureStudyRequest r) {
  if (r.models.empty() && !r.from.empty() && fs::exists(fs::path(r.from) / "models"))
    r.models = (fs::path(r.from) / "models").string();
  if (r.models.empty()) throw BadInput("--models: a model directory is required");
  requireSameWorld(r.models);
  const fs::path configPath = fs::path(r.models) / "config.json";
  const learning::LearnerConfig config = fs::exists(configPath)
                                             ? resolveLearnerConfig(configPath.string())
                                             : learning::makeDefaultLearnerConfig();
  if (r.threads < 1 || r.threads > 64) throw BadInput("--threads: must lie in [1, 64]");
  std::vector<EvaluationRow> rows;
  Evaluation fresh;
  if (!r.from.empty()) {
    rows = readEvaluationCsv((fs::path(r.from) / "evaluation.csv").string());
    if (rows.empty()) throw BadInput("--from: '" + r.from + "' holds no evaluation trials");
  }
  if (r.out.empty()) throw BadInput("--out: a directory is required");
  requireFreshDirectory(r.out);
  const auto t0 = std::chrono::steady_clock::now();
  if (r.from.empty()) {  // evaluate first, as `causact evaluate` would
    const learning::ModelFile model = loadModelDirectory(r.models);
    std::string locPath = r.locations;
    if (locPath.empty() && fs::exists(fs::path(r.models) / "locations.csv"))
      locPath = (fs::path(r.models) / "locations.csv").string();
    const std::vector<NamedLocation> locations =
        locPath.empty() ? defaultLocations() : readLocationsCsv(locPath);
    EvaluationOptions options;
    options.trials = r.trials;
    options.seed = r.seed;
    options.threads = r.threads;
    options.setFromConfig(config);
    fresh = evaluateModel(model, locations, options);
  }
  fs::create_directories(r.out);
  auto put = [&](const std::string& name, const std::string& text) {
    writeFileAtomically((fs::path(r.out) / name).string(), text);
  };
  if (r.from.empty()) {
    put("evaluation.csv", fresh.csv);
    rows = readEvaluationCsv((fs::path(r.out) / "evaluation.csv").string());
  }
  const std::vector<StudiedTrial> trials = runFailureStudy(rows, config, r.threads);
  json summary = summarizeFailureStudy(trials);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  summary["version"] = kVersion;
  summary["models"] = r.models;
  summary["from"] = r.from.empty() ? json(nullptr) : json(r.from);
  summary["seed"] = r.seed;
  summary["trials_per_cell"] = r.from.empty() ? json(r.trials) : json(nullptr);
  summary["wall_s"] = wall;
  summary["threads"] = r.threads;
  put("failures.csv", failuresCsv(trials));
  put("trials.csv", studiedTrialsCsv(trials));
  put("summary.json", summary.dump(2) + "\n");
  try {
    drawFigureAtomically("failure_attribution.py", {(fs::path(r.out) / "summary.json").string()},
                         fs::path(r.out) / "attribution.png");
  } catch (const std::runtime_error& e) {
    std::cerr << "warning: attribution.png not drawn: " << e.what() << "\n";
  }
  std::cout << attributionTable(summary) << "re-runs reproduced " << summary["reproduced"].get<int>()
            << " of " << trials.size() << " evaluation outcomes; " << std::fixed
            << std::setprecision(1) << wall << " s\nwrote " << r.out << "\n";
}

struct DynamicsStudyRequest {
  std::string models, out;
  DynamicsStudyOptions options;
};

void runDynamicsStudyCommand(const DynamicsStudyRequest& r) {
  const json study = runDynamicsStudy(r.models, r.out, r.options);
  for (const json& a : study["actions"]) {
    std::cout << std::left << std::setw(18) << a["action"].get<std::string>() << std::right
              << a["successes"].get<int>() << "/" << a["trials"].get<int>() << " succeeded; shown:";
    for (const json& p : a["picked"])
      std::cout << " " << p["dir"].get<std::string>()
                << (p["success"].get<bool>() ? "" : " (" + p["mechanism"].get<std::string>() + ")");
    std::cout << "\n";
  }
  std::cout << std::fixed << std::setprecision(1) << study["wall_s"].get<double>() << " s\nwrote "
            << (fs::path(r.out) / "index.html").string() << "\n";
}

void addDynamicsStudy(CLI::App* study) {
  auto r = std::make_shared<DynamicsStudyRequest>();
  CLI::App* cmd = study->add_subcommand(
      "dynamics",
      "For every learned action at one location, a successful and a failed trial with their "
      "dynamics figures and filmstrips, on one HTML page");
  cmd->add_option("--models", r->models, "Model directory")->required();
  cmd->add_option("--out", r->out, "Directory to create")->required();
  cmd->add_option("--location", r->options.location,
                  "Location name in the models' locations.csv (default: the first seen one)");
  addStageList(*cmd, "--stages", r->options.stages,
               "Stages whose actions to show, comma-separated (default: every trained stage)");
  cmd->add_option("--trials", r->options.trials, "Evaluation trials per action")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--seed", r->options.seed, "Seed of the evaluation's placement jitter")
      ->capture_default_str();
  cmd->add_option("--threads", r->options.threads, "Evaluation trials run at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--frames", r->options.frames, "Frames per filmstrip")
      ->capture_default_str()
      ->check(CLI::Range(2, 24));
  cmd->add_option("--view", r->options.view, "Filmstrip view: side, top or eye")
      ->capture_default_str()
      ->check(CLI::IsMember({"side", "top", "eye"}));
  cmd->callback([r] { runDynamicsStudyCommand(*r); });
}

}  // namespace

void addStudyCommand(CLI::App& app) {
  CLI::App* study = app.add_subcommand("study", "Studies of trained models: failures, dynamics");
  study->require_subcommand(1);
  auto r = std::make_shared<FailureStudyRequest>();
  CLI::App* cmd = study->add_subcommand(
      "failures",
      "Label every failed evaluation trial by its mechanism and re-run every trial with gravity, "
      "velocity-dependent and computed-torque feed-forward and doubled gains");
  cmd->add_option("--models", r->models, "Model directory (default: <--from>/models)");
  cmd->add_option("--from", r->from,
                  "Evaluation or curriculum directory whose evaluation.csv to re-run (default: "
                  "evaluate the models first)");
  cmd->add_option("--out", r->out, "Directory to create")->required();
  cmd->add_option("--locations", r->locations, "Locations CSV for the evaluation (no --from)");
  cmd->add_option("--trials", r->trials, "Evaluation trials per cell (no --from)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--seed", r->seed, "Seed of the evaluation's location jitter (no --from)")
      ->capture_default_str();
  cmd->add_option("--threads", r->threads, "Trials run at once (results do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->callback([r] { runFailureStudyCommand(*r); });
  addDynamicsStudy(study);
}

}  // namespace causact
