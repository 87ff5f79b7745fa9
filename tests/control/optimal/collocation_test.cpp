// Hermite–Simpson collocation solved by Ipopt against analytic optima, and its derivatives
// against central finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/optimal/arm_problem.h"
#include "control/optimal/hermite_simpson.h"
#include "control/optimal/ipopt_solver.h"
#include "control/world.h"

namespace causact::optimal {
namespace {

/// ẋ = A x + B u with x = (p, ṗ, …) a chain of integrators; min ∫ u².
class IntegratorChain : public OptimalControlProblem {
 public:
  explicit IntegratorChain(int order) : order_(order) {}
  int stateSize() const override { return order_; }
  int controlSize() const override { return 1; }
  ADVector dynamics(const ADVector& x, const ADVector& u) const override {
    ADVector dx(order_);
    for (int i = 0; i + 1 < order_; ++i) dx[i] = x[i + 1];
    dx[order_ - 1] = u[0];
    return dx;
  }
  AD runningCost(const ADVector&, const ADVector& u) const override { return u[0] * u[0]; }

 private:
  int order_;
};

/// Rest to rest from 0 to 1 in time T: every state but the first 0 at both ends.
SolveResult solveRestToRest(HermiteSimpson& nlp, int order) {
  Eigen::VectorXd start = Eigen::VectorXd::Zero(order), end = Eigen::VectorXd::Zero(order);
  end[0] = 1;
  nlp.setKnotStateBounds(0, Bounds::fixed(start));
  nlp.setKnotStateBounds(nlp.mesh().intervals(), Bounds::fixed(end));
  return solveWithIpopt(nlp, Eigen::VectorXd::Zero(nlp.variables()));
}

// min ∫ a² over [0, T], p: 0 → 1, v: 0 → 0: a(t) = 6/T² − 12 t/T³, p(t) = 3 s² − 2 s³ (s = t/T).
TEST(Collocation, DoubleIntegratorMinimumEffortIsLinearAcceleration) {
  const IntegratorChain chain(2);
  const double T = 1.5;
  HermiteSimpson nlp(chain, Mesh::uniform(T, 20));
  const SolveResult r = solveRestToRest(nlp, 2);
  ASSERT_TRUE(r.converged) << r.status;
  Eigen::MatrixXd x, u;
  nlp.unpack(r.z, x, u);
  for (int p = 0; p < nlp.points(); ++p) {
    const double t = nlp.pointTime(p), s = t / T;
    EXPECT_NEAR(u(p, 0), 6 / (T * T) - 12 * t / (T * T * T), 1e-4) << "t " << t;
    EXPECT_NEAR(x(p, 0), 3 * s * s - 2 * s * s * s, 1e-4) << "t " << t;
  }
  EXPECT_NEAR(r.objective, 12 / (T * T * T), 1e-6);  // ∫ a² dt
  EXPECT_LT(r.constraintViolation, 1e-8);
}

// min ∫ jerk² with position, velocity and acceleration at rest at both ends: the minimum-jerk
// reach of Flash & Hogan (1985), p(s) = 10 s³ − 15 s⁴ + 6 s⁵.
TEST(Collocation, PointMassMinimumJerkIsTheQuintic) {
  const IntegratorChain chain(3);
  const double T = 0.8;
  HermiteSimpson nlp(chain, Mesh::uniform(T, 50));
  const SolveResult r = solveRestToRest(nlp, 3);
  ASSERT_TRUE(r.converged) << r.status;
  Eigen::MatrixXd x, u;
  nlp.unpack(r.z, x, u);
  for (int p = 0; p < nlp.points(); ++p) {
    const double s = nlp.pointTime(p) / T;
    EXPECT_NEAR(x(p, 0), 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5), 1e-3);
    EXPECT_NEAR(x(p, 1) * T, 30 * s * s - 60 * std::pow(s, 3) + 30 * std::pow(s, 4), 1e-3);
  }
}

TEST(Collocation, SplitMeshPutsTheSplitOnAKnot) {
  const Mesh m = Mesh::splitAt(2.0, 50, 0.73);
  EXPECT_EQ(m.intervals(), 50);
  EXPECT_NEAR(m.knots[m.nearestKnot(0.73)], 0.73, 1e-15);
  EXPECT_NEAR(m.knots.back(), 2.0, 1e-15);
  for (int k = 0; k < m.intervals(); ++k) EXPECT_GT(m.knots[k + 1], m.knots[k]);
}

/// The arm problem at a random decision vector: each cost's constraints, Jacobian and objective
/// gradient against central differences of the values.
void checkDerivatives(OptimalCost cost) {
  WorldParameters p;
  p.body.contact = false;
  World world(p, nullptr, {0.35, 0.0});
  const ArmProblem arm(RigidArmModel::fromBody(world.body()), cost);
  HermiteSimpson nlp(arm, Mesh::splitAt(1.0, 6, 0.4));
  // a point constraint on the palm's velocity at the split, as a matched strike has
  const RigidArmModel model = arm.model();
  nlp.addPointConstraint({"palm velocity", 2, [model](const ADVector& x) {
                            const Eigen::Matrix<AD, 3, 1> v = calcPalmVelocity<AD>(
                                model, Eigen::Matrix<AD, 3, 1>(x.segment<3>(0)),
                                Eigen::Matrix<AD, 3, 1>(x.segment<3>(3)));
                            return ADVector(v);
                          },
                          Eigen::Vector3d(0.1, 0.2, -0.3)});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  Eigen::VectorXd z(nlp.variables());
  for (int i = 0; i < z.size(); ++i) z[i] = unit(rng);
  for (int pnt = 0; pnt < nlp.points(); ++pnt) z[nlp.stateOffset(pnt) + 1] += 1.0;  // pitch ≈ 1
  nlp.evaluate(z);
  const Eigen::VectorXd c0 = nlp.constraintValues(), jac = nlp.jacobianValues();
  const Eigen::VectorXd grad = nlp.objectiveGradient();
  std::vector<int> rows, cols;
  nlp.jacobianStructure(rows, cols);
  ASSERT_EQ(static_cast<int>(rows.size()), nlp.jacobianNonzeros());
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(nlp.constraints(), nlp.variables());
  for (std::size_t k = 0; k < rows.size(); ++k) dense(rows[k], cols[k]) += jac[k];
  const double h = 1e-6;
  double worst = 0, scale = 0;
  for (int j = 0; j < z.size(); ++j) {
    Eigen::VectorXd zp = z, zm = z;
    zp[j] += h;
    zm[j] -= h;
    nlp.evaluate(zp);
    const Eigen::VectorXd cp = nlp.constraintValues();
    const double fp = nlp.objective();
    nlp.evaluate(zm);
    const Eigen::VectorXd cm = nlp.constraintValues();
    const double fm = nlp.objective();
    const Eigen::VectorXd column = (cp - cm) / (2 * h);
    worst = std::max(worst, (column - dense.col(j)).lpNorm<Eigen::Infinity>());
    scale = std::max(scale, column.lpNorm<Eigen::Infinity>());
    EXPECT_NEAR(grad[j], (fp - fm) / (2 * h), 1e-6 * std::max(1.0, std::abs(grad[j]))) << j;
  }
  // every nonzero of the central differences lies in the declared structure
  EXPECT_LT(worst, 1e-6 * scale) << "largest Jacobian entry " << scale;
  EXPECT_EQ(c0.size(), nlp.constraints());
}

TEST(Collocation, ArmJacobianAndGradientEqualCentralDifferences) {
  checkDerivatives(OptimalCost::Effort);
  checkDerivatives(OptimalCost::TorqueChange);
}

}  // namespace
}  // namespace causact::optimal
