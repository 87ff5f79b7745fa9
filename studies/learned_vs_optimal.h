// The learned-versus-optimal study (`causact study learned-vs-optimal`): every evaluation trial
// of a model (each action at each location) re-run and recorded, and its optimal counterparts —
// the effort-optimal and the torque-change-optimal movement matched to it (learned_trial.h) —
// solved, compared with it (costs, hand path, speed, smoothness: movement_metrics.h) and replayed
// in the full world, open loop and tracking.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/optimal/arm_problem.h"
#include "control/optimal/ipopt_solver.h"
#include "studies/failure_study.h"
#include "studies/movement_metrics.h"

namespace causact {

/// One optimal counterpart of a learned trial.
struct OptimalCounterpart {
  optimal::OptimalCost cost = optimal::OptimalCost::Effort;
  optimal::SolveResult solve;       ///< status, iterations, objective, violation, wall time (z cleared)
  double effort = 0, torqueChange = 0;  ///< its ∫Στ², ∫Στ̇²
  MovementMetrics metrics;          ///< of its palm path at the learned trial's sample times
  /// Replays: open loop [0], tracking [1]: tactile class, event ("" none), and whether it gives
  /// the learned trial's outcome (its event if it made one, else its tactile class).
  std::array<std::string, 2> replayTactile, replayEvent;
  std::array<bool, 2> replaySame{false, false};
  std::vector<std::array<double, 3>> angles, palm;  ///< at the learned sample times
};

/// One evaluation trial and its counterparts.
struct LearnedVsOptimalRow {
  EvaluationRow row;
  std::string action;               ///< touch, grasp, …, "bend (lever)"
  bool learnedSuccess = false;      ///< of the re-run
  std::string learnedTactile, learnedEvent;
  bool matched = false;             ///< it touched its object: there is a movement to match
  double contactTime = 0;           ///< [s]
  bool velocityMatched = false;
  int viaPoints = 0;
  MovementMetrics learned;
  double learnedEffort = 0, learnedTorqueChange = 0;
  std::vector<double> t;            ///< sample times up to contact [s]
  std::vector<std::array<double, 3>> learnedAngles, learnedPalm;
  std::vector<OptimalCounterpart> optimal;  ///< effort, torque change (when matched)
};

struct LearnedVsOptimalOptions {
  int intervals = 50;
  int threads = 1;  ///< rows at once (the Ipopt solves take turns); results do not depend on it
};

/// Runs the study on `rows` (an evaluation's), with the trial settings of `config`.
std::vector<LearnedVsOptimalRow> runLearnedVsOptimal(const std::vector<EvaluationRow>& rows,
                                                     const learning::LearnerConfig& config,
                                                     const LearnedVsOptimalOptions& options);

/// comparison.csv: one row per (trial, cost) pair, and one per unmatched trial; the same for
/// the same rows on any thread count.
std::string comparisonCsv(const std::vector<LearnedVsOptimalRow>& rows);
/// The joint and palm paths of one row, learned and optimal, at its sample times.
std::string trajectoryCsv(const LearnedVsOptimalRow& row);
/// summary.json: per action and set and per cost, medians and quartiles of the ratios and
/// metrics, replay outcome shares, and every solve that did not converge with its status.
nlohmann::json summarizeLearnedVsOptimal(const std::vector<LearnedVsOptimalRow>& rows);
/// The solves' wall times per cost [s]: quartiles, the largest, and every one in row order
/// (for run.json: timings vary from run to run, the results above do not).
nlohmann::json solveTimesJson(const std::vector<LearnedVsOptimalRow>& rows);

}  // namespace causact
