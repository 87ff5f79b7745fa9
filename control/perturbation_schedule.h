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
struct PerturbationSchedule {
  ArmAngles goal{};                       ///< θg [rad]
  std::vector<ArmAngles> perturbations;   ///< Δ1 [, Δ2] [rad]
  double removalDistance = 0.10;          ///< d: palm centre to target point [m]
  double reachTolerance = 0.05;           ///< ‖q − (θg + Δ1)‖ that counts as reached [rad]

  int phaseCount() const { return static_cast<int>(perturbations.size()) + 1; }
  bool isFinal(int phase) const { return phase >= static_cast<int>(perturbations.size()); }
  /// Ends on reaching a posture (true) or on the hand's distance (false).
  bool endsOnReach(int phase) const {
    return phase + 1 < static_cast<int>(perturbations.size());
  }

  /// The goal the controller pursues in `phase` [rad].
  ArmAngles activeGoal(int phase) const {
    ArmAngles g = goal;
    if (!isFinal(phase))
      for (int j = 0; j < 3; ++j) g[j] += perturbations[phase][j];
    return g;
  }

  /// Witness for leaving `phase`: positive while it holds, ≤ 0 once it ends.
  /// `q` are the arm angles, `handToTarget` the palm–target distance [m].
  double witness(int phase, const ArmAngles& q, double handToTarget) const {
    if (isFinal(phase)) return 1.0;
    const ArmAngles g = activeGoal(phase);
    double e2 = 0;
    for (int j = 0; j < 3; ++j) e2 += (q[j] - g[j]) * (q[j] - g[j]);
    const double reached = std::sqrt(e2) - reachTolerance;
    if (endsOnReach(phase)) return reached;
    return std::min(handToTarget - removalDistance, reached);
  }
};

}  // namespace causact
