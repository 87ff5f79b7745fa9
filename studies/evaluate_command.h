// `causact evaluate`: the paper's evaluation protocol (§3, Fig. 7) for the stages trained so far.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "learning/stage.h"

namespace CLI {
class App;
}

namespace causact {

/// What to evaluate and where to write it.
struct EvaluateRequest {
  std::string models;               ///< directory with model.causact
  std::string out;                  ///< directory to create (must not hold files)
  std::string locations;            ///< CSV; default: the model's locations.csv, else built-in
  int trials = 1;                   ///< trials per (stage, request, location) cell
  std::uint64_t seed = 1;           ///< for the location jitter of repeated trials
  int threads = 1;                  ///< parallel workers; results do not depend on it
  std::vector<learning::Stage> stages;  ///< stages to evaluate; default: every trained stage
};

/// Noise-free trials at every location of every set (evaluateModel); writes
/// `out`/evaluation.csv (stage, request, location, set, x, y, success, outcome,
/// failure, score per trial), `out`/summary.json (rates per stage and set
/// averaged over locations, per program and per object, the t-test p-values,
/// trials per cell, seed, version, models) and `out`/locations.csv.
/// @throws BadInput for a bad request (nothing is written then).
void runEvaluate(const EvaluateRequest& request);

/// Registers `evaluate` on `app`: its options, and a callback that runs it.
void addEvaluateCommand(CLI::App& app);

}  // namespace causact
