// One optimal movement of the rigid arm matched to a learned trial: from a posture at rest to
// the posture where the learned trial first touched its target, at the same time, through the
// postures where its perturbation phases switched, and, for strikes and causative actions, with
// the palm's velocity at contact; torques within the PID's limits, angles within the joint
// ranges. Solved by Hermite–Simpson collocation with Ipopt.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "control/optimal/arm_problem.h"
#include "control/optimal/hermite_simpson.h"
#include "control/optimal/ipopt_solver.h"
#include "control/optimal/optimal_trajectory.h"

namespace causact::optimal {

/// What the movement must do. It starts at rest; with the torque-change cost its torque starts
/// at the one that holds the start posture against gravity.
struct MovementTarget {
  ArmAngles start{};          ///< posture at t = 0, at rest [rad]
  double duration = 0;        ///< [s]
  ArmAngles end{};            ///< posture at `duration` [rad]
  /// The palm centre's velocity at `duration`, W [m/s]; free if absent.
  std::optional<Eigen::Vector3d> endPalmVelocity;
  /// Interior postures: at viaTimes[i] (in (0, duration), increasing) the arm is at viaPostures[i].
  std::vector<double> viaTimes;
  std::vector<ArmAngles> viaPostures;
};

/// Largest joint rate the optimizer may use [rad/s] (far above any the PID reaches).
inline constexpr double kMaxJointRate = 40.0;

class OptimalMovement {
 public:
  /// Sets up the problem (mesh: `intervals` equal intervals between consecutive via times,
  /// shared in proportion to their lengths, so each via time is a knot).
  /// @throws std::invalid_argument if the target is outside the joint ranges or malformed.
  OptimalMovement(const RigidArmModel& model, OptimalCost cost, const MovementTarget& target,
                  const std::array<double, 3>& torqueLimit, int intervals = 50);

  /// Solves from a smooth guess (smoothstep between the postures, its inverse-dynamics
  /// torques); returns the result and keeps the trajectory.
  const SolveResult& solve(const SolveOptions& options = {});

  const SolveResult& result() const { return result_; }
  const OptimalTrajectory& trajectory() const { return trajectory_; }
  const HermiteSimpson& transcription() const { return *nlp_; }
  const ArmProblem& problem() const { return *problem_; }
  const MovementTarget& target() const { return target_; }

  /// Of the solved trajectory at t [s]: angles [rad], rates [rad/s], actuation torque [N·m].
  Eigen::Vector3d angles(double t) const;
  Eigen::Vector3d rates(double t) const;
  Eigen::Vector3d torque(double t) const;
  /// ∫ Σ τ² dt and ∫ Σ τ̇² dt of the solved trajectory (Simpson's rule on the points; τ̇ of the
  /// effort solution by differentiating its quadratic torque) [N²·m²·s], [N²·m²/s].
  double effortCost() const;
  double torqueChangeCost() const;

 private:
  std::unique_ptr<ArmProblem> problem_;
  std::unique_ptr<HermiteSimpson> nlp_;
  MovementTarget target_;
  std::array<double, 3> torqueLimit_;
  SolveResult result_;
  OptimalTrajectory trajectory_;
};

/// A mesh of `intervals` intervals on [0, duration] with a knot at each of `times` (interior,
/// increasing): equal intervals within each segment, at least one per segment, shared in
/// proportion to the segments' lengths.
Mesh meshWithKnotsAt(double duration, int intervals, const std::vector<double>& times);

}  // namespace causact::optimal
