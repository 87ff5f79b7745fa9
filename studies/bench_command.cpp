#include "studies/bench_command.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "studies/cli_errors.h"
#include "studies/cli_options.h"
#include "studies/output_files.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <sstream>

#include "biomech/arm_kinematics.h"
#include "causact/version.h"
#include "control/trial.h"
#include "studies/training_bench.h"

namespace causact {

using nlohmann::json;

namespace {

struct StandardTrial {
  std::string name;
  TrialSpec spec;
};

/// The three standard trials, 2 s each, from the rest posture.
std::vector<StandardTrial> standardTrials() {
  const ArmParameters arm;
  const HandParameters hand;
  std::vector<StandardTrial> trials;
  {
    // free reach: palm to a point in the air, no object, nothing touched
    TrialSpec s;
    s.object = "none";
    s.schedule.goal = *solvePalmCentre(arm, hand, {0.38, -0.05, 0.25});
    trials.push_back({"free_reach", s});
  }
  {
    // reach whose goal closes the hand's C around the cylinder: contact
    TrialSpec s;
    s.object = "cylinder";
    s.at = {0.40, 0.0};
    s.schedule.goal = *solvePalmCentre(arm, hand, {0.40 - 0.044, -0.044, 0.085});
    trials.push_back({"contact_reach", s});
  }
  {
    // perturbed strike: approach from above-left, removed near the cylinder
    TrialSpec s;
    s.object = "cylinder";
    s.at = {0.40, 0.0};
    s.schedule.goal = *solvePalmCentre(arm, hand, {0.40 - 0.044, -0.044, 0.085});
    s.schedule.perturbations = {{0.2, -0.4, 0.0}};
    trials.push_back({"perturbed_strike", s});
  }
  return trials;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

json runBench(const BenchRequest& request) {
  // a bad --models fails before anything runs
  const std::optional<learning::ModelFile> models =
      request.trainingTrials > 0 ? loadBenchModels(request.models) : std::nullopt;
  json result = {{"version", kVersion},
                 {"repeats", request.repeats},
                 {"accuracy", request.accuracy},
                 {"integrators", json::object()},
                 {"ratio_cvode_over_cpodes", json::object()},
                 {"realtime_factor", json::object()},
                 {"steps", json::object()},
                 {"outcomes", json::object()}};
  for (StandardTrial& trial : standardTrials()) {
    json times = json::object(), steps = json::object();
    for (IntegratorKind kind : {IntegratorKind::Cvode, IntegratorKind::CPodes, IntegratorKind::RKMerson}) {
      trial.spec.integrator.kind = kind;
      trial.spec.integrator.fallback = std::nullopt;  // each integrator timed on its own
      trial.spec.integrator.accuracy = request.accuracy;
      std::vector<double> walls;
      TrialOutcome outcome;
      for (int r = 0; r < request.repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        const TrialRecord rec = runTrial(trial.spec);
        walls.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        outcome = rec.outcome;
      }
      const std::string key = std::string(toString(kind)) + "_s";
      times[key] = median(walls);
      steps[toString(kind)] = outcome.steps;
      result["outcomes"][trial.name][toString(kind)] = {
          {"tactile", toString(outcome.tactile.winner)},
          {"failure", outcome.failure.empty() ? json(nullptr) : json(outcome.failure)}};
    }
    result["integrators"][trial.name] = times;
    result["steps"][trial.name] = steps;
    result["ratio_cvode_over_cpodes"][trial.name] =
        times["cvode_s"].get<double>() / times["cpodes_s"].get<double>();
    result["realtime_factor"][trial.name] = trial.spec.duration / times["cvode_s"].get<double>();
  }
  if (request.trainingTrials > 0)
    result["training"] = runTrainingBench(request.trainingTrials, models);
  return result;
}

std::string formatBench(const json& r) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3);
  s << "trial              cvode [s]  cpodes [s]  rkmerson [s]  cvode/cpodes  realtime(cvode)\n";
  for (const auto& [name, t] : r["integrators"].items())
    s << std::left << std::setw(18) << name << std::right << std::setw(10) << t["cvode_s"].get<double>()
      << std::setw(12) << t["cpodes_s"].get<double>() << std::setw(14) << t["rkmerson_s"].get<double>()
      << std::setw(14) << r["ratio_cvode_over_cpodes"][name].get<double>() << std::setw(16)
      << std::setprecision(1) << r["realtime_factor"][name].get<double>() << "x\n"
      << std::setprecision(3);
  if (r.contains("training"))
    for (const auto& [stage, t] : r["training"].items())
      s << "training " << stage << ": " << t["trials"].get<int>() << " trials in "
        << t["wall_s"].get<double>() << " s, " << t["trials_per_s"].get<double>()
        << " trials/s (first trials of the default schedule)\n";
  return s.str();
}

void addBenchCommand(CLI::App& app) {
  auto r = std::make_shared<BenchRequest>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Time the standard trials under CVODE, CPodes and RK-Merson (median of repeats)");
  cmd->add_option("--json", r->jsonPath, "Also write the results to this JSON file");
  cmd->add_option("--repeats", r->repeats, "Runs per trial and integrator")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  cmd->add_option("--accuracy", r->accuracy, "Relative tolerance for all integrators")
      ->capture_default_str()
      ->check(CLI::Range(1e-10, 1e-1));
  cmd->add_option("--training-trials", r->trainingTrials,
                  "Also time this many trials of each stage trainer (0: skip)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  cmd->add_option("--models", r->models, "Reach model directory, to time the simple trainer too");
  cmd->callback([r] {
    if (!r->jsonPath.empty()) {
      if (std::filesystem::exists(r->jsonPath))
        throw BadInput("--json: '" + r->jsonPath + "' exists; choose a new file");
      requireNewFile(r->jsonPath, ".json", false, "--json");
    }
    const auto result = runBench(*r);
    std::cout << formatBench(result);
    if (!r->jsonPath.empty()) {
      writeFileAtomically(r->jsonPath, result.dump(2) + "\n");
      std::cout << "wrote " << r->jsonPath << "\n";
    }
  });
}

}  // namespace causact
