// A continuous optimal-control problem as the collocation sees it: states x and controls u,
// dynamics ẋ = f(x, u), a running cost L(x, u) integrated over a fixed time, bounds, and point
// constraints h(x(t_k)) = target at mesh knots. f, L and h are written once on forward-mode
// automatic-differentiation scalars, which give the transcription its exact first derivatives.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace causact::optimal {

/// Most states plus controls a problem may have (the derivative vectors live on the stack).
inline constexpr int kMaxVariables = 24;
using Derivatives = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxVariables, 1>;
/// A scalar carrying its derivatives with respect to one point's (x, u).
using AD = Eigen::AutoDiffScalar<Derivatives>;
using ADVector = Eigen::Matrix<AD, Eigen::Dynamic, 1>;

/// Lower and upper bounds, one pair per entry (±infinity for none: use ±1e20, Ipopt's).
struct Bounds {
  Eigen::VectorXd lower, upper;
  static Bounds free(int n);
  static Bounds fixed(const Eigen::VectorXd& value);
};

/// h(x) = target at one knot of the mesh.
struct PointConstraint {
  std::string name;
  int knot = 0;
  std::function<ADVector(const ADVector& x)> h;
  Eigen::VectorXd target;
};

/// The problem.
class OptimalControlProblem {
 public:
  virtual ~OptimalControlProblem() = default;
  virtual int stateSize() const = 0;
  virtual int controlSize() const = 0;
  /// ẋ = f(x, u).
  virtual ADVector dynamics(const ADVector& x, const ADVector& u) const = 0;
  /// The running cost L(x, u) ≥ 0, integrated over the duration.
  virtual AD runningCost(const ADVector& x, const ADVector& u) const = 0;
};

}  // namespace causact::optimal
