// The perturbation map: one trial for every perturbation Δ on a grid around a goal
// (paper §2.2: a simple action is a perturbation of the touch goal). It shows which
// share of the perturbations a stage explores produces each tactile class or event
// at a location, i.e. how much of Δ-space a network can find and learn there.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/trial.h"

namespace causact {

/// What to map: a base trial (object, placement, goal, removal distance, duration)
/// and the values each Δ component takes; the grid is their cube, az slowest.
struct PerturbationMapSpec {
  TrialSpec base;              ///< its perturbations are replaced by each cell's Δ
  std::vector<double> values;  ///< Δ values per component [rad]
  int threads = 1;             ///< parallel workers; results do not depend on it
};

/// One cell of the map.
struct PerturbationMapCell {
  ArmAngles delta{};     ///< Δ (az, pitch, elbow) [rad]
  TrialOutcome outcome;  ///< its trial's outcome
};

/// The cell's label: the failure label if the trial failed, else the tactile class
/// for the cylinder (or no object), the recognised event (or "none") otherwise.
std::string cellLabel(const TrialSpec& base, const TrialOutcome& outcome);

/// Checks a spec before anything runs.
/// @throws std::invalid_argument if the values are empty or not finite, threads < 1,
///         or the base trial is invalid (validateTrialSpec).
void validatePerturbationMapSpec(const PerturbationMapSpec& spec);

/// Runs every cell; cell i is Δ = (v[i / n²], v[(i / n) % n], v[i % n]) for n values.
/// @throws std::invalid_argument as validatePerturbationMapSpec.
std::vector<PerturbationMapCell> runPerturbationMap(const PerturbationMapSpec& spec);

/// Counts of each label, and the share of the grid [0, 1].
nlohmann::json summarizePerturbationMap(const PerturbationMapSpec& spec,
                                        const std::vector<PerturbationMapCell>& cells);

/// Writes `dir`/map.csv (one row per cell: d_az, d_pitch, d_elbow, label, tactile class
/// and score, grasp/slap/punch scores, event and score, failure, then the longest
/// thumb–finger opposition and its mean squeeze, grasp or not) and `dir`/map.json
/// (version, base trial spec, values, counts and shares). `dir` must be fresh.
/// Returns the summary it wrote (summarizePerturbationMap).
/// @throws BadInput if `dir` holds files already.
nlohmann::json writePerturbationMap(const std::string& dir, const PerturbationMapSpec& spec,
                          const std::vector<PerturbationMapCell>& cells);

}  // namespace causact
