// The perturbation map: a cube of Δ around a goal, one trial per cell.
#include "studies/perturbation_map.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "causact/version.h"
#include "learning/trial_record.h"
#include "studies/output_files.h"
#include "studies/trial_files.h"

namespace causact {

using nlohmann::json;

std::string cellLabel(const TrialSpec& base, const TrialOutcome& o) {
  if (!o.failure.empty()) return o.failure;
  if (base.object == "cylinder" || base.object == "none") return toString(o.tactile.winner);
  return o.event.event ? toString(*o.event.event) : std::string("none");
}

void validatePerturbationMapSpec(const PerturbationMapSpec& spec) {
  if (spec.values.empty()) throw std::invalid_argument("values: need at least one Δ value");
  for (double v : spec.values)
    if (!std::isfinite(v)) throw std::invalid_argument("values: not a finite number");
  if (spec.threads < 1) throw std::invalid_argument("threads: must be ≥ 1");
  validateTrialSpec(spec.base);
  // every cell's goal + Δ within the margin the trial accepts: the cube's corners tell
  const auto [lo, hi] = std::minmax_element(spec.values.begin(), spec.values.end());
  for (double d : {*lo, *hi}) {
    TrialSpec corner = spec.base;
    corner.schedule.perturbations = {{d, d, d}};
    try {
      validateTrialSpec(corner);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("values: Δ = " + std::to_string(d) + " rad: " + e.what());
    }
  }
}

std::vector<PerturbationMapCell> runPerturbationMap(const PerturbationMapSpec& spec) {
  validatePerturbationMapSpec(spec);

  const std::size_t n = spec.values.size();
  std::vector<PerturbationMapCell> cells(n * n * n);
  for (std::size_t i = 0; i < cells.size(); ++i)
    cells[i].delta = {spec.values[i / (n * n)], spec.values[(i / n) % n], spec.values[i % n]};

  // Each cell is an independent trial from the rest state, written to its own slot.
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < cells.size(); i = next++) {
      TrialSpec trial = spec.base;
      trial.schedule.perturbations = {cells[i].delta};
      cells[i].outcome = runTrial(trial).outcome;
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < spec.threads; ++t) workers.emplace_back(work);
  work();
  for (auto& w : workers) w.join();
  return cells;
}

json summarizePerturbationMap(const PerturbationMapSpec& spec,
                              const std::vector<PerturbationMapCell>& cells) {
  std::map<std::string, int> counts;
  for (const auto& c : cells) ++counts[cellLabel(spec.base, c.outcome)];
  json byLabel = json::object();
  for (const auto& [label, k] : counts)
    byLabel[label] = {{"count", k}, {"share", cells.empty() ? 0.0 : double(k) / cells.size()}};
  return {{"cells", cells.size()}, {"outcomes", byLabel}};
}

json writePerturbationMap(const std::string& dir, const PerturbationMapSpec& spec,
                          const std::vector<PerturbationMapCell>& cells) {
  namespace fs = std::filesystem;
  requireFreshDirectory(dir);
  fs::create_directories(dir);
  std::ostringstream csv;
  csv << std::setprecision(17);
  csv << "d_az,d_pitch,d_elbow,label,tactile,tactile_score,grasp_score,slap_score,punch_score,"
         "event,event_score,failure,grasp_hold_s,grasp_squeeze_n,integrator,fallback_reason\n";
  for (const auto& c : cells) {
    const TrialOutcome& o = c.outcome;
    csv << c.delta[0] << ',' << c.delta[1] << ',' << c.delta[2] << ','
        << cellLabel(spec.base, o) << ',' << toString(o.tactile.winner) << ','
        << o.tactile.score << ',' << o.tactile.richScores[0] << ',' << o.tactile.richScores[1]
        << ',' << o.tactile.richScores[2] << ','
        << (o.event.event ? toString(*o.event.event) : std::string("none")) << ','
        << o.event.score << ',' << o.failure << ',' << o.tactile.graspHold << ','
        << o.tactile.graspSqueeze << ',' << toString(o.integrator) << ','
        << learning::csvField(o.fallbackReason) << '\n';
  }
  writeFileAtomically((fs::path(dir) / "map.csv").string(), csv.str());
  json base = trialSpecJson(spec.base);
  base.erase("perturbations_rad");
  json summary = summarizePerturbationMap(spec, cells);
  const json record = {{"version", kVersion},
                       {"base_trial", base},
                       {"values_rad", spec.values},
                       {"summary", summary}};
  writeFileAtomically((fs::path(dir) / "map.json").string(), record.dump(2) + "\n");
  return summary;
}

}  // namespace causact
