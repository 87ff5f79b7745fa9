#include "control/optimal/optimal_trajectory.h"

#include <algorithm>

namespace causact::optimal {

OptimalTrajectory::OptimalTrajectory(HermiteSimpson& nlp, const Eigen::VectorXd& z)
    : knots_(nlp.mesh().knots) {
  nlp.unpack(z, x_, u_);
  f_.resize(nlp.points(), x_.cols());
  for (int p = 0; p < nlp.points(); ++p) {
    times_.push_back(nlp.pointTime(p));
    const int nx = static_cast<int>(x_.cols()), nu = static_cast<int>(u_.cols());
    ADVector x(nx), u(nu);
    for (int i = 0; i < nx; ++i) x[i] = AD(x_(p, i));
    for (int i = 0; i < nu; ++i) u[i] = AD(u_(p, i));
    const ADVector dx = nlp.problem().dynamics(x, u);
    for (int i = 0; i < nx; ++i) f_(p, i) = dx[i].value();
  }
}

int OptimalTrajectory::interval(double t) const {
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), t);
  const int k = static_cast<int>(it - knots_.begin()) - 1;
  return std::clamp(k, 0, static_cast<int>(knots_.size()) - 2);
}

Eigen::VectorXd OptimalTrajectory::state(double t) const {
  t = std::clamp(t, 0.0, duration());
  const int k = interval(t);
  const double h = knots_[k + 1] - knots_[k], s = t - knots_[k];
  const Eigen::VectorXd fa = f_.row(2 * k).transpose(), fm = f_.row(2 * k + 1).transpose(),
                        fb = f_.row(2 * k + 2).transpose();
  return x_.row(2 * k).transpose() + fa * s + 0.5 * (-3 * fa + 4 * fm - fb) * s * s / h +
         (2 * fa - 4 * fm + 2 * fb) * s * s * s / (3 * h * h);
}

Eigen::VectorXd OptimalTrajectory::control(double t) const {
  t = std::clamp(t, 0.0, duration());
  const int k = interval(t);
  const double h = knots_[k + 1] - knots_[k], s = (t - knots_[k]) / h;  // s in [0, 1]
  // Lagrange basis through s = 0, ½, 1
  const double la = 2 * (s - 0.5) * (s - 1), lm = -4 * s * (s - 1), lb = 2 * s * (s - 0.5);
  return la * u_.row(2 * k).transpose() + lm * u_.row(2 * k + 1).transpose() +
         lb * u_.row(2 * k + 2).transpose();
}

}  // namespace causact::optimal
