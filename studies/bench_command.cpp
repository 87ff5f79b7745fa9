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
#include "studies/trial_files.h"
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
  {
    // causative pair (Algorithm 3): two perturbations that open the door, a seed-1 causative
    // training trial of the default curriculum (world revision 10)
    TrialSpec s;
    s.object = "door";
    s.at = {0.3134, 0.1459};
    s.schedule.goal = {0.2352, 1.6074, 1.5236};
    s.schedule.perturbations = {{-0.2246, 0.4330, 0.5650}, {0.4536, -0.5611, 0.0649}};
    trials.push_back({"causative_pair", s});
  }
  return trials;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

std::vector<std::string> standardTrialNames() {
  std::vector<std::string> names;
  for (const StandardTrial& t : standardTrials()) names.push_back(t.name);
  return names;
}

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
                 {"counters", json::object()},
                 {"outcomes", json::object()}};
  std::vector<IntegratorKind> kinds;
  for (const std::string& name : request.integrators) kinds.push_back(parseIntegratorKind(name));
  if (kinds.empty()) kinds = {IntegratorKind::Cvode, IntegratorKind::CPodes, IntegratorKind::RKMerson};
  for (StandardTrial& trial : standardTrials()) {
    if (!request.trials.empty() &&
        std::find(request.trials.begin(), request.trials.end(), trial.name) == request.trials.end())
      continue;
    json times = json::object(), steps = json::object();
    for (IntegratorKind kind : kinds) {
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
      steps[toString(kind)] = outcome.counters.steps;
      result["counters"][trial.name][toString(kind)] = integratorCountersJson(outcome.counters);
      result["outcomes"][trial.name][toString(kind)] = {
          {"tactile", toString(outcome.tactile.winner)},
          {"event", outcome.event.event ? json(toString(*outcome.event.event)) : json(nullptr)},
          {"end_time_s", outcome.endTime},
          {"failure", outcome.failure.empty() ? json(nullptr) : json(outcome.failure)}};
    }
    result["integrators"][trial.name] = times;
    result["steps"][trial.name] = steps;
    if (times.contains("cvode_s") && times.contains("cpodes_s"))
      result["ratio_cvode_over_cpodes"][trial.name] =
          times["cvode_s"].get<double>() / times["cpodes_s"].get<double>();
    if (times.contains("cvode_s"))
      result["realtime_factor"][trial.name] = trial.spec.duration / times["cvode_s"].get<double>();
  }
  if (request.trainingTrials > 0)
    result["training"] = runTrainingBench(request.trainingTrials, models);
  return result;
}

std::string formatBench(const json& r) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3);
  const auto cell = [](const json& table, const std::string& key, int width, int digits) {
    std::ostringstream c;
    c << std::fixed << std::setprecision(digits) << std::setw(width);
    if (table.contains(key)) c << table[key].get<double>();
    else c << "-";
    return c.str();
  };
  s << "trial              cvode [s]  cpodes [s]  rkmerson [s]  cvode/cpodes  realtime(cvode)\n";
  for (const auto& [name, t] : r["integrators"].items())
    s << std::left << std::setw(18) << name << std::right << cell(t, "cvode_s", 10, 3)
      << cell(t, "cpodes_s", 12, 3) << cell(t, "rkmerson_s", 14, 3)
      << cell(r["ratio_cvode_over_cpodes"], name, 14, 3) << cell(r["realtime_factor"], name, 15, 1)
      << (r["realtime_factor"].contains(name) ? "x\n" : "\n");
  // the integrators' work per simulated second of each trial (what the wall times pay for)
  s << std::setprecision(0)
    << "per simulated second  integrator   steps  rhs evals  of them Jacobian  Jacobians  Newton setups\n";
  const auto perSecond = [](const json& count, double seconds) {
    std::ostringstream c;
    c << std::fixed << std::setprecision(0);
    if (count.is_null()) c << "-";
    else c << count.get<double>() / seconds;
    return c.str();
  };
  for (const auto& [name, byKind] : r["counters"].items())
    for (const char* kind : {"cvode", "cpodes"}) {
      if (!byKind.contains(kind)) continue;
      const json& c = byKind[kind];
      const double seconds = r["outcomes"][name][kind]["end_time_s"].get<double>();
      if (seconds <= 0) continue;
      s << std::left << std::setw(22) << name << std::setw(10) << kind << std::right << std::setw(8)
        << perSecond(c["steps"], seconds) << std::setw(11) << perSecond(c["rhs_evaluations"], seconds)
        << std::setw(18) << perSecond(c["jacobian_rhs_evaluations"], seconds) << std::setw(11)
        << perSecond(c["jacobian_evaluations"], seconds) << std::setw(15)
        << perSecond(c["newton_setups"], seconds) << "\n";
    }
  s << std::setprecision(3);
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
  cmd->add_option("--trials", r->trials, "Standard trials to run, comma-separated (default: all)")
      ->delimiter(',')
      ->check(CLI::IsMember(standardTrialNames()));
  cmd->add_option("--integrators", r->integrators,
                  "Integrators to run, comma-separated: cvode, cpodes, rkmerson (default: all)")
      ->delimiter(',')
      ->check(CLI::IsMember({"cvode", "cpodes", "rkmerson"}));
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
