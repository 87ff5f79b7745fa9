#include "control/optimal/arm_problem.h"

namespace causact::optimal {

const char* toString(OptimalCost c) {
  switch (c) {
    case OptimalCost::Effort: return "effort";
    case OptimalCost::TorqueChange: return "torque-change";
  }
  return "effort";
}

std::optional<OptimalCost> parseOptimalCost(const std::string& s) {
  for (OptimalCost c : {OptimalCost::Effort, OptimalCost::TorqueChange})
    if (s == toString(c)) return c;
  return std::nullopt;
}

ADVector ArmProblem::dynamics(const ADVector& x, const ADVector& u) const {
  using V3 = Eigen::Matrix<AD, 3, 1>;
  const V3 q = x.segment<3>(0), rate = x.segment<3>(3);
  const V3 tau = cost_ == OptimalCost::Effort ? V3(u.head<3>()) : V3(x.segment<3>(6));
  ADVector dx(stateSize());
  dx.segment<3>(0) = rate;
  dx.segment<3>(3) = calcForwardDynamics<AD>(model_, q, rate, tau);
  if (cost_ == OptimalCost::TorqueChange) dx.segment<3>(6) = u.head<3>();
  return dx;
}

AD ArmProblem::runningCost(const ADVector&, const ADVector& u) const {
  return u.head<3>().squaredNorm();  // τ (effort) or τ̇ (torque change)
}

}  // namespace causact::optimal
