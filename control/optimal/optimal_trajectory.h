// A solved collocation as a function of time: the Hermite–Simpson interpolants between the
// points (Kelly 2017, §4.4 and Appendix B.2): on each interval the state is the cubic whose
// derivative is the quadratic through f_k, f_m, f_k+1, and the control the quadratic through
// u_k, u_m, u_k+1.
#pragma once

#include <Eigen/Core>

#include "control/optimal/hermite_simpson.h"

namespace causact::optimal {

class OptimalTrajectory {
 public:
  OptimalTrajectory() = default;
  /// From the transcription's points at `z` (it evaluates `nlp` at z for the derivatives).
  OptimalTrajectory(HermiteSimpson& nlp, const Eigen::VectorXd& z);

  double duration() const { return knots_.empty() ? 0.0 : knots_.back(); }
  /// State and control at t, clamped to [0, duration].
  Eigen::VectorXd state(double t) const;
  Eigen::VectorXd control(double t) const;

  /// Every point (knots and midpoints) in time order.
  const std::vector<double>& pointTimes() const { return times_; }
  const Eigen::MatrixXd& pointStates() const { return x_; }    ///< points × nx
  const Eigen::MatrixXd& pointControls() const { return u_; }  ///< points × nu

 private:
  int interval(double t) const;
  std::vector<double> knots_, times_;
  Eigen::MatrixXd x_, u_, f_;  ///< per point: state, control, ẋ
};

}  // namespace causact::optimal
