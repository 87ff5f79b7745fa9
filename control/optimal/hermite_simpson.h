// Direct collocation by the separated Hermite–Simpson method (Kelly 2017, "An introduction to
// trajectory optimization: how to do your own direct collocation", SIAM Review 59(4), §4 and
// Appendix B): states and controls are decision variables at every knot and at every interval's
// midpoint; on each interval [t_k, t_k+1] of length h,
//   Simpson:  x_k+1 − x_k − h/6 (f_k + 4 f_m + f_k+1) = 0,
//   Hermite:  x_m − (x_k + x_k+1)/2 − h/8 (f_k − f_k+1) = 0,
// and the cost is Simpson's quadrature of L. The constraint Jacobian is given block by block:
// each interval's defects depend only on its three points.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "control/optimal/optimal_control_problem.h"

namespace causact::optimal {

/// Where the transcription puts the points of a mesh.
struct Mesh {
  std::vector<double> knots;  ///< t_0 < t_1 < … < t_N [s]
  int intervals() const { return static_cast<int>(knots.size()) - 1; }
  /// N equal intervals on [0, duration].
  static Mesh uniform(double duration, int intervals);
  /// Equal intervals on [0, split] and on [split, duration], `intervals` in all (at least one
  /// each, shared in proportion to the lengths), so that `split` is a knot: splitKnot().
  static Mesh splitAt(double duration, int intervals, double split);
  /// The knot nearest `t`.
  int nearestKnot(double t) const;
};

/// The transcribed problem: decision vector z = (x_0, u_0, x_m0, u_m0, x_1, u_1, …, x_N, u_N),
/// constraints (Simpson defects, Hermite defects) per interval, then the point constraints.
class HermiteSimpson {
 public:
  HermiteSimpson(const OptimalControlProblem& problem, Mesh mesh);

  int variables() const { return (2 * mesh_.intervals() + 1) * width(); }
  int constraints() const;
  int points() const { return 2 * mesh_.intervals() + 1; }  ///< knots and midpoints
  int width() const { return nx_ + nu_; }                   ///< variables per point
  int stateOffset(int point) const { return point * width(); }  ///< point 2k: knot k
  double pointTime(int point) const;
  const Mesh& mesh() const { return mesh_; }
  const OptimalControlProblem& problem() const { return problem_; }

  /// Path bounds on every point's state and control; knot overrides (e.g. fixed ends) after.
  void setPathBounds(const Bounds& state, const Bounds& control);
  void setKnotStateBounds(int knot, const Bounds& state);
  void addPointConstraint(PointConstraint c);
  const std::vector<PointConstraint>& pointConstraints() const { return points_; }
  void variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;

  /// Evaluates f, L and their derivatives at every point of z (cached for the calls below).
  void evaluate(const Eigen::VectorXd& z);
  double objective() const;
  Eigen::VectorXd objectiveGradient() const;
  Eigen::VectorXd constraintValues() const;
  /// The Jacobian's structure (row, column pairs, fixed order) and its values in that order.
  void jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const;
  Eigen::VectorXd jacobianValues() const;
  int jacobianNonzeros() const;

  /// z from per-point states and controls (points() rows each).
  Eigen::VectorXd pack(const Eigen::MatrixXd& states, const Eigen::MatrixXd& controls) const;
  /// States (points() × nx) and controls (points() × nu) of z.
  void unpack(const Eigen::VectorXd& z, Eigen::MatrixXd& states, Eigen::MatrixXd& controls) const;

 private:
  struct PointValue {
    Eigen::VectorXd f;          ///< ẋ
    Eigen::MatrixXd df;         ///< ∂f/∂(x, u), nx × width
    double L = 0;
    Eigen::VectorXd dL;         ///< ∂L/∂(x, u)
  };
  const OptimalControlProblem& problem_;
  Mesh mesh_;
  int nx_, nu_;
  Bounds stateBounds_, controlBounds_;
  std::vector<std::pair<int, Bounds>> knotBounds_;
  std::vector<PointConstraint> points_;
  Eigen::VectorXd z_;
  std::vector<PointValue> values_;
  std::vector<Eigen::VectorXd> pointH_;   ///< each point constraint's h
  std::vector<Eigen::MatrixXd> pointDh_;  ///< and its ∂h/∂x
};

}  // namespace causact::optimal
