// The arm's optimal-control problems (RigidArmModel dynamics): reach a posture at a fixed time
// with the least effort ∫ Σ τ² dt, or the least torque change ∫ Σ τ̇² dt (Uno, Kawato & Suzuki
// 1989, "Formation and control of optimal trajectory in human multijoint arm movement",
// Biological Cybernetics 61), the torques then being states and their rates the controls.
#pragma once

#include <optional>
#include <string>

#include "control/optimal/optimal_control_problem.h"
#include "control/optimal/rigid_arm_model.h"

namespace causact::optimal {

enum class OptimalCost {
  Effort,        ///< ∫ Σ τ² dt [N²·m²·s]; x = (q, u), controls τ
  TorqueChange,  ///< ∫ Σ τ̇² dt [N²·m²/s]; x = (q, u, τ), controls τ̇
};

/// "effort", "torque-change".
const char* toString(OptimalCost c);
/// Inverse of toString; nullopt for any other text.
std::optional<OptimalCost> parseOptimalCost(const std::string& s);

/// ẋ = (u, M⁻¹(τ − b u + g − C)[, τ̇]) with the cost of `cost`.
class ArmProblem : public OptimalControlProblem {
 public:
  ArmProblem(RigidArmModel model, OptimalCost cost) : model_(std::move(model)), cost_(cost) {}

  int stateSize() const override { return cost_ == OptimalCost::Effort ? 6 : 9; }
  int controlSize() const override { return 3; }
  ADVector dynamics(const ADVector& x, const ADVector& u) const override;
  AD runningCost(const ADVector& x, const ADVector& u) const override;

  /// The joint torques of a point's state and control [N·m].
  Eigen::Vector3d torques(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
    return cost_ == OptimalCost::Effort ? Eigen::Vector3d(u.head<3>()) : Eigen::Vector3d(x.tail<3>());
  }

  const RigidArmModel& model() const { return model_; }
  OptimalCost cost() const { return cost_; }

 private:
  RigidArmModel model_;
  OptimalCost cost_;
};

}  // namespace causact::optimal
