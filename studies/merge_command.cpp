#include "studies/merge_command.h"

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "causact/version.h"
#include "studies/cli_errors.h"
#include "studies/merged_runs.h"
#include "studies/output_files.h"
#include "studies/staged_directory.h"
#include "studies/plot_scripts.h"

namespace causact {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct MergeArguments {
  std::vector<std::string> dirs;
  std::string out;
  bool allowMixed = false;
};

std::string percentCell(const json& rates, const std::string& key) {
  if (!rates.contains(key)) return "        -        ";
  const json& r = rates[key];
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << std::setw(5) << 100 * r["mean"].get<double>() << " ["
    << std::setw(5) << 100 * r["ci95"][0].get<double>() << ", " << std::setw(5)
    << 100 * r["ci95"][1].get<double>() << "] sd " << std::setw(4) << 100 * r["sd"].get<double>()
    << " worst " << std::setw(5) << 100 * r["worst"]["rate"].get<double>() << " (seed "
    << r["worst"]["seed"].get<std::uint64_t>() << ")";
  return s.str();
}

void runMerge(const MergeArguments& a) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::string> skipped;
  const std::vector<FinishedRun> runs = collectFinishedRuns(a.dirs, skipped);
  requireOneWorld(runs, a.allowMixed);
  StagedDirectory staged(a.out);
  json merged = mergeRuns(runs);
  merged["version"] = kVersion;
  merged["inputs"] = a.dirs;
  merged["incomplete_runs_left_out"] = skipped;
  const fs::path out = staged.path();
  writeFileAtomically((out / "merged.json").string(), merged.dump(2) + "\n");
  writeFileAtomically((out / "merged.csv").string(), mergedCsv(merged));
  try {
    drawFigureAtomically("merged_figure7.py", {(out / "merged.json").string()}, out / "figure7.png");
  } catch (const std::runtime_error& e) {
    std::cerr << "warning: figure7.png not drawn: " << e.what() << "\n";
  }
  staged.commit();
  std::cout << "mean [95 % CI], standard deviation and worst seed over seeds, %\n";
  for (const json& g : merged["configurations"]) {
    std::cout << g["label"].get<std::string>() << " (" << g["runs"].get<int>() << " runs)\n";
    for (const char* stage : {"reach", "simple", "causative"}) {
      if (!g["rates"].contains(std::string(stage) + "/seen")) continue;
      std::cout << "  " << std::left << std::setw(10) << stage << std::right << " seen "
                << percentCell(g["rates"], std::string(stage) + "/seen") << "   unseen "
                << percentCell(g["rates"], std::string(stage) + "/unseen");
      const std::string test = std::string(stage) + "_seen_gt_unseen";
      if (g["tests"].contains(test))
        std::cout << "   seen>unseen p " << std::setprecision(3) << g["tests"][test]["p"].get<double>();
      std::cout << "\n";
    }
    if (g["tests"].contains("simple_vs_causative"))
      std::cout << "  simple vs causative p " << std::setprecision(3)
                << g["tests"]["simple_vs_causative"]["p"].get<double>() << " (paper 0.04)\n";
  }
  if (!skipped.empty()) std::cout << skipped.size() << " incomplete runs left out\n";
  std::cout << "merged " << runs.size() << " runs in " << std::fixed << std::setprecision(2)
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
            << " s\nwrote " << a.out << "\n";
}

}  // namespace

void addMergeCommand(CLI::App& app) {
  auto a = std::make_shared<MergeArguments>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Summarise many curricula (sweeps or curriculum directories) per configuration "
               "over seeds: means, 95 % intervals, the paper's tests across seeds");
  cmd->add_option("dirs", a->dirs, "Sweep or curriculum directories")->required();
  cmd->add_option("--out", a->out, "Directory to create")->required();
  cmd->add_flag("--allow-mixed", a->allowMixed, "Merge runs of different versions or world revisions");
  cmd->callback([a] { runMerge(*a); });
}

}  // namespace causact
