#include "control/optimal/optimal_movement.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace causact::optimal {

Mesh meshWithKnotsAt(double duration, int intervals, const std::vector<double>& times) {
  std::vector<double> bounds{0.0};
  for (double t : times) {
    if (!(t > bounds.back() && t < duration))
      throw std::invalid_argument("mesh: interior knot times must increase inside (0, duration)");
    bounds.push_back(t);
  }
  bounds.push_back(duration);
  const int segments = static_cast<int>(bounds.size()) - 1;
  if (intervals < segments) throw std::invalid_argument("mesh: fewer intervals than segments");
  // largest-remainder share of the intervals, at least one each
  std::vector<int> share(segments, 1);
  int left = intervals - segments;
  std::vector<double> want(segments);
  for (int s = 0; s < segments; ++s) want[s] = left * (bounds[s + 1] - bounds[s]) / duration;
  for (int s = 0; s < segments; ++s) {
    const int whole = static_cast<int>(std::floor(want[s]));
    share[s] += whole;
    want[s] -= whole;
  }
  int given = 0;
  for (int s : share) given += s;
  while (given < intervals) {
    const int s = static_cast<int>(std::max_element(want.begin(), want.end()) - want.begin());
    ++share[s];
    want[s] = -1;
    ++given;
  }
  Mesh m;
  m.knots.push_back(0.0);
  for (int s = 0; s < segments; ++s)
    for (int k = 1; k <= share[s]; ++k)
      m.knots.push_back(k == share[s] ? bounds[s + 1]
                                      : bounds[s] + (bounds[s + 1] - bounds[s]) * k / share[s]);
  return m;
}

namespace {

Eigen::Vector3d vec(const ArmAngles& a) { return {a[0], a[1], a[2]}; }

void requireInRange(const RigidArmModel& m, const ArmAngles& q, const std::string& what) {
  for (int j = 0; j < 3; ++j)
    if (!(q[j] >= m.range[j].low && q[j] <= m.range[j].high))
      throw std::invalid_argument(what + ": joint " + std::to_string(j) + " at " +
                                  std::to_string(q[j]) + " rad is outside its range");
}

}  // namespace

OptimalMovement::OptimalMovement(const RigidArmModel& model, OptimalCost cost,
                                 const MovementTarget& target,
                                 const std::array<double, 3>& torqueLimit, int intervals)
    : problem_(std::make_unique<ArmProblem>(model, cost)),
      target_(target),
      torqueLimit_(torqueLimit) {
  if (!(target.duration > 0)) throw std::invalid_argument("optimal: the duration must be > 0");
  if (target.viaTimes.size() != target.viaPostures.size())
    throw std::invalid_argument("optimal: one via posture per via time");
  requireInRange(model, target.start, "start");
  requireInRange(model, target.end, "end");
  for (const ArmAngles& v : target.viaPostures) requireInRange(model, v, "via posture");
  nlp_ = std::make_unique<HermiteSimpson>(*problem_,
                                          meshWithKnotsAt(target.duration, intervals, target.viaTimes));
  const int nx = problem_->stateSize();
  Bounds state = Bounds::free(nx), control = Bounds::free(3);
  for (int j = 0; j < 3; ++j) {
    state.lower[j] = model.range[j].low;
    state.upper[j] = model.range[j].high;
    state.lower[3 + j] = -kMaxJointRate;
    state.upper[3 + j] = kMaxJointRate;
    Bounds& torque = cost == OptimalCost::Effort ? control : state;
    const int at = cost == OptimalCost::Effort ? j : 6 + j;
    torque.lower[at] = -torqueLimit[j];
    torque.upper[at] = torqueLimit[j];
  }
  nlp_->setPathBounds(state, control);
  Bounds start = state;
  for (int j = 0; j < 3; ++j) {
    start.lower[j] = start.upper[j] = target.start[j];
    start.lower[3 + j] = start.upper[3 + j] = 0;  // at rest
  }
  if (cost == OptimalCost::TorqueChange) {
    // held at rest before the movement: the torque that balances gravity (else the optimum is
    // any constant torque, with no torque change at all)
    const Eigen::Vector3d hold = -calcGravityForce<double>(model, vec(target.start));
    for (int j = 0; j < 3; ++j) start.lower[6 + j] = start.upper[6 + j] = hold[j];
  }
  nlp_->setKnotStateBounds(0, start);
  Bounds end = state;
  for (int j = 0; j < 3; ++j) end.lower[j] = end.upper[j] = target.end[j];
  nlp_->setKnotStateBounds(nlp_->mesh().intervals(), end);
  for (std::size_t i = 0; i < target.viaTimes.size(); ++i) {
    Bounds via = state;
    for (int j = 0; j < 3; ++j) via.lower[j] = via.upper[j] = target.viaPostures[i][j];
    nlp_->setKnotStateBounds(nlp_->mesh().nearestKnot(target.viaTimes[i]), via);
  }
  if (target.endPalmVelocity) {
    const RigidArmModel& m = problem_->model();
    nlp_->addPointConstraint(
        {"palm velocity at contact", nlp_->mesh().intervals(),
         [&m](const ADVector& x) {
           return ADVector(calcPalmVelocity<AD>(m, Eigen::Matrix<AD, 3, 1>(x.segment<3>(0)),
                                                Eigen::Matrix<AD, 3, 1>(x.segment<3>(3))));
         },
         *target.endPalmVelocity});
  }
}

const SolveResult& OptimalMovement::solve(const SolveOptions& options) {
  // guess: smoothstep between consecutive postures, its rates, its inverse-dynamics torques
  std::vector<double> times{0.0};
  std::vector<Eigen::Vector3d> postures{vec(target_.start)};
  for (std::size_t i = 0; i < target_.viaTimes.size(); ++i) {
    times.push_back(target_.viaTimes[i]);
    postures.push_back(vec(target_.viaPostures[i]));
  }
  times.push_back(target_.duration);
  postures.push_back(vec(target_.end));
  const RigidArmModel& m = problem_->model();
  const int n = nlp_->points(), nx = problem_->stateSize();
  Eigen::MatrixXd x(n, nx), u(n, 3);
  for (int p = 0; p < n; ++p) {
    const double t = nlp_->pointTime(p);
    std::size_t s = 0;
    while (s + 2 < times.size() && t > times[s + 1]) ++s;
    const double len = times[s + 1] - times[s], r = std::clamp((t - times[s]) / len, 0.0, 1.0);
    const Eigen::Vector3d d = postures[s + 1] - postures[s];
    const Eigen::Vector3d q = postures[s] + d * (3 * r * r - 2 * r * r * r);
    const Eigen::Vector3d qd = d * (6 * r - 6 * r * r) / len;
    const Eigen::Vector3d qdd = d * (6 - 12 * r) / (len * len);
    Eigen::Vector3d tau = calcInverseDynamics<double>(m, q, qd, qdd, true) + m.jointDamping * qd;
    for (int j = 0; j < 3; ++j) tau[j] = std::clamp(tau[j], -torqueLimit_[j], torqueLimit_[j]);
    x.row(p).head<3>() = q.transpose();
    x.row(p).segment<3>(3) = qd.transpose();
    if (problem_->cost() == OptimalCost::Effort) {
      u.row(p) = tau.transpose();
    } else {
      x.row(p).tail<3>() = tau.transpose();
      u.row(p).setZero();
    }
  }
  result_ = solveWithIpopt(*nlp_, nlp_->pack(x, u), options);
  trajectory_ = OptimalTrajectory(*nlp_, result_.z);
  return result_;
}

Eigen::Vector3d OptimalMovement::angles(double t) const {
  return trajectory_.state(t).head<3>();
}

Eigen::Vector3d OptimalMovement::rates(double t) const {
  return trajectory_.state(t).segment<3>(3);
}

Eigen::Vector3d OptimalMovement::torque(double t) const {
  return problem_->torques(trajectory_.state(t), trajectory_.control(t));
}

namespace {

/// Simpson's rule over the transcription's points of `value(point)`.
template <class F>
double simpson(const HermiteSimpson& nlp, F value) {
  double sum = 0;
  for (int k = 0; k < nlp.mesh().intervals(); ++k) {
    const double h = nlp.mesh().knots[k + 1] - nlp.mesh().knots[k];
    sum += h / 6 * (value(2 * k) + 4 * value(2 * k + 1) + value(2 * k + 2));
  }
  return sum;
}

}  // namespace

double OptimalMovement::effortCost() const {
  const Eigen::MatrixXd& x = trajectory_.pointStates();
  const Eigen::MatrixXd& u = trajectory_.pointControls();
  return simpson(*nlp_, [&](int p) {
    return problem_->torques(x.row(p).transpose(), u.row(p).transpose()).squaredNorm();
  });
}

double OptimalMovement::torqueChangeCost() const {
  const Eigen::MatrixXd& u = trajectory_.pointControls();
  if (problem_->cost() == OptimalCost::TorqueChange)
    return simpson(*nlp_, [&](int p) { return u.row(p).squaredNorm(); });
  // effort: τ is the quadratic through (τ_k, τ_m, τ_k+1) on each interval; its rate at the
  // three points, from the Lagrange basis' derivatives
  double sum = 0;
  const Mesh& mesh = nlp_->mesh();
  for (int k = 0; k < mesh.intervals(); ++k) {
    const double h = mesh.knots[k + 1] - mesh.knots[k];
    const Eigen::RowVectorXd a = u.row(2 * k), m = u.row(2 * k + 1), b = u.row(2 * k + 2);
    const Eigen::RowVectorXd ra = (-3 * a + 4 * m - b) / h, rm = (b - a) / h,
                             rb = (a - 4 * m + 3 * b) / h;
    // the rate is linear, its square quadratic: Simpson is exact
    sum += h / 6 * (ra.squaredNorm() + 4 * rm.squaredNorm() + rb.squaredNorm());
  }
  return sum;
}

}  // namespace causact::optimal
