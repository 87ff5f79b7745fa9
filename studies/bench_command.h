// `causact bench`: wall time of standard trials under each integrator.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace CLI {
class App;
}

namespace causact {

/// What to measure.
struct BenchRequest {
  int repeats = 3;           ///< runs per (trial, integrator); the median is reported
  double accuracy = 1e-4;    ///< the same relative tolerance for every integrator
  std::string jsonPath;      ///< optional: write the results here
  int trainingTrials = 0;    ///< > 0: also time this many trials of each stage trainer
  std::string models;        ///< reach model directory for the simple trainer's timing
  /// Standard trials to run (empty: all), e.g. for a profile of one kind of trial.
  std::vector<std::string> trials;
  /// Integrators to run, in this order (empty: CVODE, CPodes, RK-Merson).
  std::vector<std::string> integrators;
};

/// The names of the standard trials, in the order runBench() runs them.
std::vector<std::string> standardTrialNames();

/// Runs the standard trials (a free reach, a reach ending in contact with the
/// cylinder, a perturbed strike, a causative pair at the door) with CVODE, CPodes and
/// RK-Merson; returns integrators.<trial>.{cvode_s,cpodes_s,rkmerson_s},
/// ratio_cvode_over_cpodes.<trial>, realtime_factor.<trial> (CVODE), steps and
/// counters.<trial>.<integrator> (IntegratorCounters); with trainingTrials, also
/// training.<stage> (runTrainingBench).
nlohmann::json runBench(const BenchRequest& request);

/// A short table of runBench()'s result.
std::string formatBench(const nlohmann::json& result);

/// Registers `bench` on `app`: its options, and a callback that runs it.
void addBenchCommand(CLI::App& app);

}  // namespace causact
