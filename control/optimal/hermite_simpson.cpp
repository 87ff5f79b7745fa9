#include "control/optimal/hermite_simpson.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace causact::optimal {

Bounds Bounds::free(int n) {
  return {Eigen::VectorXd::Constant(n, -1e20), Eigen::VectorXd::Constant(n, 1e20)};
}

Bounds Bounds::fixed(const Eigen::VectorXd& value) { return {value, value}; }

Mesh Mesh::uniform(double duration, int intervals) {
  if (!(duration > 0) || intervals < 1)
    throw std::invalid_argument("mesh: needs a positive duration and at least one interval");
  Mesh m;
  for (int k = 0; k <= intervals; ++k) m.knots.push_back(duration * k / intervals);
  return m;
}

Mesh Mesh::splitAt(double duration, int intervals, double split) {
  if (!(split > 0 && split < duration) || intervals < 2)
    throw std::invalid_argument("mesh: the split must lie inside (0, duration), with 2+ intervals");
  const int first = std::clamp(static_cast<int>(std::lround(intervals * split / duration)), 1,
                               intervals - 1);
  Mesh m;
  for (int k = 0; k <= first; ++k) m.knots.push_back(split * k / first);
  const int second = intervals - first;
  for (int k = 1; k <= second; ++k) m.knots.push_back(split + (duration - split) * k / second);
  return m;
}

int Mesh::nearestKnot(double t) const {
  int best = 0;
  for (int k = 1; k < static_cast<int>(knots.size()); ++k)
    if (std::abs(knots[k] - t) < std::abs(knots[best] - t)) best = k;
  return best;
}

HermiteSimpson::HermiteSimpson(const OptimalControlProblem& problem, Mesh mesh)
    : problem_(problem),
      mesh_(std::move(mesh)),
      nx_(problem.stateSize()),
      nu_(problem.controlSize()),
      stateBounds_(Bounds::free(nx_)),
      controlBounds_(Bounds::free(nu_)) {
  if (width() > kMaxVariables)
    throw std::invalid_argument("collocation: more than kMaxVariables states and controls");
  if (mesh_.intervals() < 1) throw std::invalid_argument("collocation: the mesh has no interval");
}

int HermiteSimpson::constraints() const {
  int n = 2 * nx_ * mesh_.intervals();
  for (const PointConstraint& c : points_) n += static_cast<int>(c.target.size());
  return n;
}

double HermiteSimpson::pointTime(int point) const {
  const int k = point / 2;
  if (point % 2 == 0) return mesh_.knots[k];
  return 0.5 * (mesh_.knots[k] + mesh_.knots[k + 1]);
}

void HermiteSimpson::setPathBounds(const Bounds& state, const Bounds& control) {
  stateBounds_ = state;
  controlBounds_ = control;
}

void HermiteSimpson::setKnotStateBounds(int knot, const Bounds& state) {
  if (knot < 0 || knot > mesh_.intervals()) throw std::invalid_argument("collocation: no such knot");
  knotBounds_.emplace_back(knot, state);
}

void HermiteSimpson::addPointConstraint(PointConstraint c) {
  if (c.knot < 0 || c.knot > mesh_.intervals()) throw std::invalid_argument("collocation: no such knot");
  points_.push_back(std::move(c));
}

void HermiteSimpson::variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower.resize(variables());
  upper.resize(variables());
  for (int p = 0; p < points(); ++p) {
    lower.segment(stateOffset(p), nx_) = stateBounds_.lower;
    upper.segment(stateOffset(p), nx_) = stateBounds_.upper;
    lower.segment(stateOffset(p) + nx_, nu_) = controlBounds_.lower;
    upper.segment(stateOffset(p) + nx_, nu_) = controlBounds_.upper;
  }
  for (const auto& [knot, b] : knotBounds_) {
    lower.segment(stateOffset(2 * knot), nx_) = b.lower;
    upper.segment(stateOffset(2 * knot), nx_) = b.upper;
  }
}

namespace {

/// `values` as AD scalars seeded with unit derivatives at positions offset…offset+n of `size`.
ADVector seeded(const Eigen::VectorXd& values, int offset, int size) {
  ADVector v(values.size());
  for (int i = 0; i < values.size(); ++i) v[i] = AD(values[i], size, offset + i);
  return v;
}

}  // namespace

void HermiteSimpson::evaluate(const Eigen::VectorXd& z) {
  if (z.size() != variables()) throw std::invalid_argument("collocation: z has the wrong size");
  z_ = z;
  values_.resize(points());
  for (int p = 0; p < points(); ++p) {
    const ADVector x = seeded(z.segment(stateOffset(p), nx_), 0, width());
    const ADVector u = seeded(z.segment(stateOffset(p) + nx_, nu_), nx_, width());
    const ADVector f = problem_.dynamics(x, u);
    const AD L = problem_.runningCost(x, u);
    PointValue& v = values_[p];
    v.f.resize(nx_);
    v.df.setZero(nx_, width());
    for (int i = 0; i < nx_; ++i) {
      v.f[i] = f[i].value();
      if (f[i].derivatives().size() == width()) v.df.row(i) = f[i].derivatives().transpose();
    }
    v.L = L.value();
    v.dL = L.derivatives().size() == width() ? Eigen::VectorXd(L.derivatives())
                                             : Eigen::VectorXd::Zero(width());
  }
  pointH_.clear();
  pointDh_.clear();
  for (const PointConstraint& c : points_) {
    const ADVector x = seeded(z.segment(stateOffset(2 * c.knot), nx_), 0, nx_);
    const ADVector h = c.h(x);
    if (h.size() != c.target.size())
      throw std::invalid_argument("collocation: point constraint '" + c.name + "' has the wrong size");
    Eigen::VectorXd value(h.size());
    Eigen::MatrixXd dh = Eigen::MatrixXd::Zero(h.size(), nx_);
    for (int i = 0; i < h.size(); ++i) {
      value[i] = h[i].value();
      if (h[i].derivatives().size() == nx_) dh.row(i) = h[i].derivatives().transpose();
    }
    pointH_.push_back(value);
    pointDh_.push_back(dh);
  }
}

double HermiteSimpson::objective() const {
  double J = 0;
  for (int k = 0; k < mesh_.intervals(); ++k) {
    const double h = mesh_.knots[k + 1] - mesh_.knots[k];
    J += h / 6 * (values_[2 * k].L + 4 * values_[2 * k + 1].L + values_[2 * k + 2].L);
  }
  return J;
}

Eigen::VectorXd HermiteSimpson::objectiveGradient() const {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(variables());
  for (int k = 0; k < mesh_.intervals(); ++k) {
    const double h = mesh_.knots[k + 1] - mesh_.knots[k];
    const double weight[3] = {h / 6, 4 * h / 6, h / 6};
    for (int i = 0; i < 3; ++i)
      g.segment(stateOffset(2 * k + i), width()) += weight[i] * values_[2 * k + i].dL;
  }
  return g;
}

Eigen::VectorXd HermiteSimpson::constraintValues() const {
  Eigen::VectorXd c(constraints());
  for (int k = 0; k < mesh_.intervals(); ++k) {
    const double h = mesh_.knots[k + 1] - mesh_.knots[k];
    const Eigen::VectorXd xa = z_.segment(stateOffset(2 * k), nx_);
    const Eigen::VectorXd xm = z_.segment(stateOffset(2 * k + 1), nx_);
    const Eigen::VectorXd xb = z_.segment(stateOffset(2 * k + 2), nx_);
    const Eigen::VectorXd& fa = values_[2 * k].f;
    const Eigen::VectorXd& fm = values_[2 * k + 1].f;
    const Eigen::VectorXd& fb = values_[2 * k + 2].f;
    c.segment(2 * nx_ * k, nx_) = xb - xa - h / 6 * (fa + 4 * fm + fb);
    c.segment(2 * nx_ * k + nx_, nx_) = xm - 0.5 * (xa + xb) - h / 8 * (fa - fb);
  }
  int row = 2 * nx_ * mesh_.intervals();
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const int n = static_cast<int>(points_[i].target.size());
    c.segment(row, n) = pointH_[i] - points_[i].target;
    row += n;
  }
  return c;
}

// Entries in this order: per interval, the Simpson rows against the knot before, the midpoint
// and the knot after (each a dense nx × width block), then the Hermite rows against the knot
// before (block), the midpoint (its state only: the identity's diagonal) and the knot after
// (block); then each point constraint against its knot's state (dense).
void HermiteSimpson::jacobianStructure(std::vector<int>& rows, std::vector<int>& cols) const {
  rows.clear();
  cols.clear();
  auto block = [&](int row0, int col0, int nr, int nc) {
    for (int i = 0; i < nr; ++i)
      for (int j = 0; j < nc; ++j) {
        rows.push_back(row0 + i);
        cols.push_back(col0 + j);
      }
  };
  for (int k = 0; k < mesh_.intervals(); ++k) {
    const int s = 2 * nx_ * k, hr = s + nx_;
    for (int p = 0; p < 3; ++p) block(s, stateOffset(2 * k + p), nx_, width());
    block(hr, stateOffset(2 * k), nx_, width());
    for (int i = 0; i < nx_; ++i) {
      rows.push_back(hr + i);
      cols.push_back(stateOffset(2 * k + 1) + i);
    }
    block(hr, stateOffset(2 * k + 2), nx_, width());
  }
  int row = 2 * nx_ * mesh_.intervals();
  for (const PointConstraint& c : points_) {
    block(row, stateOffset(2 * c.knot), static_cast<int>(c.target.size()), nx_);
    row += static_cast<int>(c.target.size());
  }
}

int HermiteSimpson::jacobianNonzeros() const {
  int n = mesh_.intervals() * (5 * nx_ * width() + nx_);
  for (const PointConstraint& c : points_) n += static_cast<int>(c.target.size()) * nx_;
  return n;
}

Eigen::VectorXd HermiteSimpson::jacobianValues() const {
  Eigen::VectorXd v(jacobianNonzeros());
  int at = 0;
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(nx_, width());  // [I 0]
  auto put = [&](const Eigen::MatrixXd& b) {
    for (int i = 0; i < b.rows(); ++i)
      for (int j = 0; j < b.cols(); ++j) v[at++] = b(i, j);
  };
  for (int k = 0; k < mesh_.intervals(); ++k) {
    const double h = mesh_.knots[k + 1] - mesh_.knots[k];
    const Eigen::MatrixXd& dfa = values_[2 * k].df;
    const Eigen::MatrixXd& dfm = values_[2 * k + 1].df;
    const Eigen::MatrixXd& dfb = values_[2 * k + 2].df;
    put(-I - h / 6 * dfa);
    put(-4 * h / 6 * dfm);
    put(I - h / 6 * dfb);
    put(-0.5 * I - h / 8 * dfa);
    for (int i = 0; i < nx_; ++i) v[at++] = 1.0;
    put(-0.5 * I + h / 8 * dfb);
  }
  for (const Eigen::MatrixXd& dh : pointDh_) put(dh);
  return v;
}

Eigen::VectorXd HermiteSimpson::pack(const Eigen::MatrixXd& states,
                                     const Eigen::MatrixXd& controls) const {
  if (states.rows() != points() || states.cols() != nx_ || controls.rows() != points() ||
      controls.cols() != nu_)
    throw std::invalid_argument("collocation: states or controls of the wrong shape");
  Eigen::VectorXd z(variables());
  for (int p = 0; p < points(); ++p) {
    z.segment(stateOffset(p), nx_) = states.row(p).transpose();
    z.segment(stateOffset(p) + nx_, nu_) = controls.row(p).transpose();
  }
  return z;
}

void HermiteSimpson::unpack(const Eigen::VectorXd& z, Eigen::MatrixXd& states,
                            Eigen::MatrixXd& controls) const {
  states.resize(points(), nx_);
  controls.resize(points(), nu_);
  for (int p = 0; p < points(); ++p) {
    states.row(p) = z.segment(stateOffset(p), nx_).transpose();
    controls.row(p) = z.segment(stateOffset(p) + nx_, nu_).transpose();
  }
}

}  // namespace causact::optimal
