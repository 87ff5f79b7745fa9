// The schedule of goal perturbations in a trial (paper §2.2, §2.3.2; Appendix Algorithm 3).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "biomech/arm_parameters.h"

namespace causact {

/// Goal and perturbations of one trial, with the rules that switch them.
///
/// Phase k < n applies goal + Δk; phase n applies the goal itself. A single
/// perturbation (simple actions) is applied from the start and removed when
/// the hand comes within `removalDistance` of the target. With two
/// (causative actions, Algorithm 3), Δ1 holds until the arm has reached
/// goal + Δ1 (joint-angle error norm ≤ `reachTolerance`), then Δ2 holds until
/// the hand is within `removalDistance`.
///
/// The last perturbation is also removed once its posture is reached, so a
/// perturbation whose posture keeps the hand farther than d from the target
/// acts as a via point instead of holding the hand away for the whole trial
/// (the paper is silent on this case; without the rule most perturbations of
/// ±0.8 rad never reach the object).
///
/// With `settleSpeed` > 0, a perturbation phase (with `settleEndsLast` false, the
/// default, only a Δ1 that Δ2 follows; with true, each one) also ends once the arm
/// has come to rest short of its posture: joint speed ‖q̇‖ below `settleSpeed` at
/// every sample for `settleTime` (the trial runner checks at its samples). An
/// object or a joint limit in the way otherwise holds Δ1 for the whole trial,
/// and Δ2 never runs (the paper, whose arm reaches θp, is silent on this; choice
/// measured: docs/experiments.md, "Settle rule"). The defaults are the learner's
/// (learner_config.h TrialParams, with the measurements that chose them); they
/// leave a schedule of one perturbation (the simple stage's) as the paper's.
/// A trial starts from the rest posture, far from every goal: the arm is past
/// 0.2 rad/s at its first sample (2.1 rad/s in a door trial at 0.34, 0), so the
/// rule does not fire before the arm has moved.
struct PerturbationSchedule {
  ArmAngles goal{};                       ///< θg [rad]
  std::vector<ArmAngles> perturbations;   ///< Δ1 [, Δ2] [rad]
  double removalDistance = 0.10;          ///< d: palm centre to target point [m]
  double reachTolerance = 0.05;           ///< ‖q − (θg + Δ1)‖ that counts as reached [rad]
  double settleSpeed = 0.2;               ///< ‖q̇‖ below which the arm is at rest; 0: never [rad/s]
  double settleTime = 0.1;                ///< how long at rest ends a phase [s]
  /// Whether the rest rule also ends the last perturbation (the simple stage's only one,
  /// Algorithm 3's Δ2), or only a Δ1 that Δ2 follows.
  bool settleEndsLast = false;

  int phaseCount() const { return static_cast<int>(perturbations.size()) + 1; }
  bool isFinal(int phase) const { return phase >= static_cast<int>(perturbations.size()); }
  /// Ends on reaching a posture (true) or on the hand's distance (false).
  bool endsOnReach(int phase) const {
    return phase + 1 < static_cast<int>(perturbations.size());
  }

  /// Whether the rest rule (`settleSpeed`, `settleTime`) may end `phase`: a
  /// perturbation phase, with the rule on, and unless `settleEndsLast` is false
  /// not the last perturbation.
  bool mayEndAtRest(int phase) const {
    return settleSpeed > 0 && !isFinal(phase) && (settleEndsLast || endsOnReach(phase));
  }

  /// The goal the controller pursues in `phase` [rad].
  ArmAngles activeGoal(int phase) const {
    ArmAngles g = goal;
    if (!isFinal(phase))
      for (int j = 0; j < 3; ++j) g[j] += perturbations[phase][j];
    return g;
  }

  /// Whether the arm's posture (true) or the hand's distance (false) ends `phase`
  /// when witness() crosses zero there.
  bool endedByPosture(int phase, const ArmAngles& q, double handToTarget) const {
    return endsOnReach(phase) || postureTerm(phase, q) <= handToTarget - removalDistance;
  }

  /// Witness for leaving `phase`: positive while it holds, ≤ 0 once it ends.
  /// `q` are the arm angles, `handToTarget` the palm–target distance [m].
  double witness(int phase, const ArmAngles& q, double handToTarget) const {
    if (isFinal(phase)) return 1.0;
    const double reached = postureTerm(phase, q);
    if (endsOnReach(phase)) return reached;
    return std::min(handToTarget - removalDistance, reached);
  }

  /// ‖q − activeGoal(phase)‖ − reachTolerance [rad].
  double postureTerm(int phase, const ArmAngles& q) const {
    const ArmAngles g = activeGoal(phase);
    double e2 = 0;
    for (int j = 0; j < 3; ++j) e2 += (q[j] - g[j]) * (q[j] - g[j]);
    return std::sqrt(e2) - reachTolerance;
  }
};

}  // namespace causact
