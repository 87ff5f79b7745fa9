#include "studies/study_command.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "causact/version.h"
#include "studies/cli_errors.h"
#include "studies/cli_options.h"
#include "studies/dynamics_study.h"
#include "studies/failure_study.h"
#include "studies/learned_vs_optimal.h"
#include "studies/output_files.h"
#include "studies/plot_scripts.h"
#include "studies/staged_directory.h"
#include "studies/study_rows.h"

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

void runFailureStudyCommand(const FailureStudyRequest& r) {
  const auto t0 = std::chrono::steady_clock::now();
  StagedDirectory staged(r.out);  // checked and made before the trials run
  const StudyRows input = prepareStudyRows(
      {r.models, r.from, r.locations, r.trials, r.seed, r.threads, {}}, staged.path().string());
  auto put = [&](const std::string& name, const std::string& text) {
    writeFileAtomically((staged.path() / name).string(), text);
  };
  const std::vector<StudiedTrial> trials = runFailureStudy(input.rows, input.config, r.threads);
  json summary = summarizeFailureStudy(trials);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  summary["version"] = kVersion;
  summary["models"] = input.models;
  summary["from"] = r.from.empty() ? json(nullptr) : json(r.from);
  summary["seed"] = r.seed;
  summary["trials_per_cell"] = r.from.empty() ? json(r.trials) : json(nullptr);
  summary["wall_s"] = wall;
  summary["threads"] = r.threads;
  put("failures.csv", failuresCsv(trials));
  put("trials.csv", studiedTrialsCsv(trials));
  put("summary.json", summary.dump(2) + "\n");
  try {
    drawFigureAtomically("failure_attribution.py", {(staged.path() / "summary.json").string()},
                         staged.path() / "attribution.png");
  } catch (const std::runtime_error& e) {
    std::cerr << "warning: attribution.png not drawn: " << e.what() << "\n";
  }
  staged.commit();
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
  addSeedOption(*cmd, r->options.seed, "Seed of the evaluation's placement jitter");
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

struct LearnedVsOptimalRequest {
  std::string models, out, locations, from;
  int trials = 1;
  std::uint64_t seed = 1;
  std::vector<learning::Stage> stages;
  LearnedVsOptimalOptions options;
};

void runLearnedVsOptimalCommand(const LearnedVsOptimalRequest& r) {
  const auto t0 = std::chrono::steady_clock::now();
  StagedDirectory staged(r.out);  // checked and made before the trials run
  const StudyRows input = prepareStudyRows(
      {r.models, r.from, r.locations, r.trials, r.seed, r.options.threads, r.stages},
      staged.path().string());
  const fs::path out = staged.path();
  const std::vector<LearnedVsOptimalRow> studied =
      runLearnedVsOptimal(input.rows, input.config, r.options);
  writeFileAtomically((out / "comparison.csv").string(), comparisonCsv(studied));
  fs::create_directories(out / "trajectories");
  std::map<std::string, int> seen;  // trials so far per action and location
  std::vector<std::pair<std::string, std::string>> actions;  // slug, label, in row order
  for (const LearnedVsOptimalRow& row : studied) {
    const std::string slug = actionSlug(row.action);
    const int k = seen[slug + "__" + row.row.location]++;
    if (!row.matched) continue;
    if (std::find(actions.begin(), actions.end(), std::make_pair(slug, row.action)) == actions.end())
      actions.emplace_back(slug, row.action);
    writeFileAtomically(
        (out / "trajectories" / (slug + "__" + row.row.location + "__" + std::to_string(k) + ".csv")).string(),
        trajectoryCsv(row));
  }
  json summary = summarizeLearnedVsOptimal(studied);
  summary["version"] = kVersion;
  summary["models"] = input.models;
  summary["from"] = r.from.empty() ? json(nullptr) : json(r.from);
  summary["seed"] = r.seed;
  summary["trials_per_cell"] = r.from.empty() ? json(r.trials) : json(nullptr);
  summary["intervals"] = r.options.intervals;
  fs::create_directories(out / "figures");
  try {
    for (const auto& [slug, label] : actions)
      drawFigureAtomically("learned_vs_optimal.py", {out.string(), "action", slug, label},
                           out / "figures" / (slug + ".png"));
    if (!actions.empty())
      drawFigureAtomically("learned_vs_optimal.py", {out.string(), "summary"},
                           out / "figures" / "cost_ratios.png");
  } catch (const std::runtime_error& e) {
    std::cerr << "warning: a figure was not drawn: " << e.what() << "\n";
  }
  writeFileAtomically((out / "summary.json").string(), summary.dump(2) + "\n");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const json run = {{"command", "study learned-vs-optimal"}, {"version", kVersion},
                    {"models", input.models}, {"threads", r.options.threads}, {"wall_s", wall},
                    {"solve_s", solveTimesJson(studied)}};
  writeFileAtomically((out / "run.json").string(), run.dump(2) + "\n");
  staged.commit();
  std::cout << "learned movement's cost over its optimal counterpart's (median), and how often the "
               "optimal movement replayed gives the learned outcome\n"
            << std::left << std::setw(15) << "cost" << std::setw(26) << "action/set" << std::right
            << std::setw(4) << "n" << std::setw(10) << "ratio" << std::setw(12) << "open loop"
            << std::setw(10) << "tracking\n";
  for (const char* cost : {"effort", "torque-change"})
    for (const auto& [key, g] : summary["by_cost"][cost].items()) {
      const char* ratio = std::string(cost) == "effort" ? "effort_ratio" : "torque_change_ratio";
      if (!g.contains(ratio) || g[ratio].is_null()) continue;
      std::cout << std::left << std::setw(15) << cost << std::setw(26) << key << std::right
                << std::setw(4) << g[ratio]["n"].get<int>() << std::fixed << std::setprecision(2)
                << std::setw(10) << g[ratio]["median"].get<double>() << std::setprecision(0)
                << std::setw(10) << 100 * g["replay_same_outcome_share"]["open-loop"].get<double>()
                << " %" << std::setw(8)
                << 100 * g["replay_same_outcome_share"]["tracking"].get<double>() << " %\n";
    }
  std::cout << summary["matched"].get<int>() << " of " << summary["trials"].get<int>()
            << " trials touched their object; " << summary["converged"].get<int>() << " of "
            << summary["solves"].get<int>() << " solves converged; " << std::setprecision(1)
            << wall << " s\nwrote " << r.out << "\n";
}

void addLearnedVsOptimalStudy(CLI::App* study) {
  auto r = std::make_shared<LearnedVsOptimalRequest>();
  CLI::App* cmd = study->add_subcommand(
      "learned-vs-optimal",
      "Every evaluation trial against its effort- and torque-change-optimal counterparts: costs, "
      "hand paths, smoothness, and replays of the optimal movements in the world");
  cmd->add_option("--models", r->models, "Model directory (default: <--from>/models)");
  cmd->add_option("--from", r->from, "Evaluation or curriculum directory whose evaluation.csv to use");
  cmd->add_option("--out", r->out, "Directory to create")->required();
  cmd->add_option("--locations", r->locations, "Locations CSV for the evaluation (no --from)");
  addStageList(*cmd, "--stages", r->stages, "Stages to compare (default: every trained stage)");
  cmd->add_option("--trials", r->trials, "Evaluation trials per cell (no --from)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  addSeedOption(*cmd, r->seed, "Seed of the evaluation's placement jitter");
  cmd->add_option("--intervals", r->options.intervals, "Collocation intervals per solve")
      ->capture_default_str()
      ->check(CLI::Range(4, 2000));
  cmd->add_option("--threads", r->options.threads, "Trials at once (results do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->callback([r] { runLearnedVsOptimalCommand(*r); });
}

}  // namespace

void addStudyCommand(CLI::App& app) {
  CLI::App* study = app.add_subcommand("study", "Studies of trained models: failures, dynamics, learned-vs-optimal");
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
  addSeedOption(*cmd, r->seed, "Seed of the evaluation's location jitter (no --from)");
  cmd->add_option("--threads", r->threads, "Trials run at once (results do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->callback([r] { runFailureStudyCommand(*r); });
  addDynamicsStudy(study);
  addLearnedVsOptimalStudy(study);
}

}  // namespace causact
