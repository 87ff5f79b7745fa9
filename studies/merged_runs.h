// Merging many curricula (`causact merge`): the runs of sweeps or single curriculum
// directories, grouped by configuration (identical config.json), summarised per stage, set,
// program and object over seeds — mean, standard deviation, 95 % confidence interval — with the
// paper's tests redone across seeds as paired t-tests over the per-seed rates (seen > unseen per
// stage, one-sided; simple against causative, two-sided; the paper's were unpaired tests over
// locations within one run: Lee-Hand & Knott 2015, §3).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace causact {

/// One finished curriculum.
struct FinishedRun {
  std::string dir;
  std::string label;       ///< its directory name without "__seed<N>"
  std::uint64_t seed = 0;
  std::string version;
  int worldRevision = 0;
  std::string config;      ///< config.json text: runs with the same text are one configuration
  nlohmann::json summary;
};

/// The runs under `dirs`: a sweep directory (runs.csv) gives its complete runs (those with
/// run.json; incomplete ones are listed in `skipped`), any other directory must be a complete
/// curriculum (summary.json, run.json, config.json, models/world.json).
/// @throws BadInput naming a directory that is neither, or a malformed file.
std::vector<FinishedRun> collectFinishedRuns(const std::vector<std::string>& dirs,
                                             std::vector<std::string>& skipped);

/// Refuses runs of different world revisions or versions unless `allowMixed`.
/// @throws BadInput naming both.
void requireOneWorld(const std::vector<FinishedRun>& runs, bool allowMixed);

/// merged.json: per configuration its label, seeds, run directories and, per rate key
/// ("simple/seen", "simple/grasp/unseen", "causative/door/seen", …), {n, mean, sd, ci95,
/// worst: {rate, seed}}; the
/// paired tests with the paper's p-values beside them.
nlohmann::json mergeRuns(const std::vector<FinishedRun>& runs);

/// merged.csv: configuration, key, n, mean, sd, ci95_low, ci95_high, worst, worst_seed.
std::string mergedCsv(const nlohmann::json& merged);

}  // namespace causact
