// The optimizer's rigid arm against the world's Simbody arm with the hand at rest and still:
// the mass matrix, the velocity-dependent terms and gravity of the three arm joints, and the
// palm centre, at random states, to 1e-8 relative.
#include <gtest/gtest.h>

#include <random>

#include "control/joint_torques.h"
#include "control/optimal/rigid_arm_model.h"
#include "control/world.h"

namespace causact::optimal {
namespace {

using namespace SimTK;

WorldParameters freeWorld() {
  WorldParameters p;
  p.body.contact = false;
  p.body.stops = false;
  return p;
}

/// |a − b| ≤ tol·max(|b|, scale): relative, with the size of the whole quantity (`scale`, e.g.
/// its largest entry) as the floor for entries near 0.
void expectClose(double a, double b, double tol, double scale, const std::string& what) {
  EXPECT_NEAR(a, b, tol * std::max(std::abs(b), scale)) << what;
}

TEST(RigidArmModel, EqualsTheWorldsArmWithTheHandAtRest) {
  World world(freeWorld(), nullptr, {0.35, 0.0});
  const ArmHand& body = world.body();
  const RigidArmModel model = RigidArmModel::fromBody(body, world.parameters().gravityAcceleration);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> frac(0.0, 1.0), rate(-3.0, 3.0);
  for (int trial = 0; trial < 25; ++trial) {
    State s = world.restState();
    ArmAngles q;
    for (int j = 0; j < 3; ++j) {
      const JointRange& r = body.arm().range[j];
      q[j] = r.low + frac(rng) * (r.high - r.low);
    }
    body.setArmAngles(s, q);
    s.updU() = 0;
    const auto ux = body.armUIndices(s);
    ::Eigen::Vector3d qe(q[0], q[1], q[2]), ue;
    for (int j = 0; j < 3; ++j) s.updU()[ux[j]] = ue[j] = rate(rng);
    world.system().realize(s, Stage::Velocity);

    Matrix M;
    world.matter().calcM(s, M);
    const ::Eigen::Matrix3d Mm = calcMassMatrix<double>(model, qe);
    double mScale = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) mScale = std::max(mScale, std::abs(M(ux[i], ux[j])));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        expectClose(Mm(i, j), M(ux[i], ux[j]), 1e-8, mScale,
                    "M(" + std::to_string(i) + "," + std::to_string(j) + ")");
    const ArmAngles minusC = calcCoriolisTorque(world.matter(), body, s);
    const ::Eigen::Vector3d C = calcVelocityTerms<double>(model, qe, ue);
    const ArmAngles g = calcGravityTorque(world.matter(), world.gravity(), body, s);
    const ::Eigen::Vector3d gm = calcGravityForce<double>(model, qe);
    const Vec3 palm = body.palmCentre(s);
    const ::Eigen::Vector3d pm = calcPalmCentre<double>(model, qe);
    double cScale = 0, gScale = 0;
    for (int j = 0; j < 3; ++j) {
      cScale = std::max(cScale, std::abs(minusC[j]));
      gScale = std::max(gScale, std::abs(g[j]));
    }
    for (int j = 0; j < 3; ++j) {
      expectClose(C[j], -minusC[j], 1e-8, cScale, "C" + std::to_string(j));
      expectClose(gm[j], g[j], 1e-8, gScale, "g" + std::to_string(j));
      expectClose(pm[j], palm[j], 1e-8, palm.norm(), "palm" + std::to_string(j));
    }
  }
}

// The model's own consistency: M symmetric positive definite; the forward dynamics inverts
// the inverse dynamics; without gravity and torque, kinetic energy changes only by viscosity.
TEST(RigidArmModel, ForwardDynamicsInvertsInverseDynamics) {
  World world(freeWorld(), nullptr, {0.35, 0.0});
  const RigidArmModel model = RigidArmModel::fromBody(world.body());
  const ::Eigen::Vector3d q(0.2, 0.9, 1.4), u(1.0, -0.5, 2.0), tau(3.0, -1.0, 0.5);
  const ::Eigen::Matrix3d M = calcMassMatrix<double>(model, q);
  EXPECT_LT((M - M.transpose()).norm(), 1e-14);
  EXPECT_GT(M.llt().matrixL().toDenseMatrix().diagonal().minCoeff(), 0.0);
  const ::Eigen::Vector3d udot = calcForwardDynamics<double>(model, q, u, tau);
  const ::Eigen::Vector3d back =
      calcInverseDynamics<double>(model, q, u, udot, true) + model.jointDamping * u;
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(back[j], tau[j], 1e-10);
  // dT/dt = uᵀ M u̇ + ½ uᵀ Ṁ u = uᵀ(τ − b u + g) − uᵀ C + ½ uᵀ Ṁ u, and uᵀ(½Ṁ u − C) = 0:
  // with τ = 0 and no gravity, dT/dt = −b |u|². Ṁ by central differences along u.
  RigidArmModel noGravity = model;
  noGravity.gravity = 0;
  const ::Eigen::Vector3d a = calcForwardDynamics<double>(noGravity, q, u, ::Eigen::Vector3d::Zero());
  const double h = 1e-6;
  const ::Eigen::Matrix3d Mdot =
      (calcMassMatrix<double>(model, q + h * u) - calcMassMatrix<double>(model, q - h * u)) / (2 * h);
  const double dT = u.dot(M * a) + 0.5 * u.dot(Mdot * u);
  EXPECT_NEAR(dT, -model.jointDamping * u.squaredNorm(), 1e-7);
}

}  // namespace
}  // namespace causact::optimal
