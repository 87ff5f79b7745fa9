// The inertial and gravitational terms of the arm+hand equations of motion
// against their definitions: C(q, u) from Christoffel symbols of the mass
// matrix (finite differences of calcM), gravity torque from the gradient of
// the gravitational potential energy.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/joint_torques.h"
#include "control/world.h"

namespace causact {
namespace {

using namespace SimTK;

/// No object, no contact surfaces. Stops off so that no stop force or energy
/// can enter anywhere (the random postures stay inside the ranges anyway).
WorldParameters freeWorld(bool gravity) {
  WorldParameters p;
  p.gravity = gravity;
  p.body.contact = false;
  p.body.stops = false;
  return p;
}

/// Random posture: arm angles uniform in the joint ranges, wrist and digit
/// angles small (±0.3 rad about neutral/relaxed), every rate uniform in ±1 rad/s.
void randomState(const World& world, std::mt19937& rng, State& s) {
  const ArmHand& body = world.body();
  std::uniform_real_distribution<double> unit(-1.0, 1.0), frac(0.0, 1.0);
  ArmAngles q;
  for (int j = 0; j < 3; ++j) {
    const JointRange& r = body.arm().range[j];
    q[j] = r.low + frac(rng) * (r.high - r.low);
  }
  body.setArmAngles(s, q);
  body.palm().setOneQ(s, 0, 0.3 * unit(rng));
  body.palm().setOneQ(s, 1, 0.3 * unit(rng));
  for (std::size_t d = 0; d < body.hand().digits.size(); ++d) {
    body.proximal(d).setOneQ(s, 0, body.hand().digits[d].restBase + 0.3 * unit(rng));
    body.distal(d).setOneQ(s, 0, body.hand().digits[d].restDistal + 0.3 * unit(rng));
  }
  for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = unit(rng);
  world.system().realize(s, Stage::Velocity);
}

/// The Christoffel formula below needs q̇ = u on every mobilizer (so that
/// ∂/∂q_k pairs with u_k). Checked, not assumed.
void expectQDotIsU(const State& s) {
  ASSERT_EQ(s.getNQ(), s.getNU());
  for (int i = 0; i < s.getNU(); ++i) ASSERT_EQ(s.getQDot()[i], s.getU()[i]) << "mobility " << i;
}

/// ∂M/∂q_k by central differences (h = 1e-5 rad: truncation ~h²·M''' ≈ 1e-11,
/// roundoff ~ε·|M|/h ≈ 1e-12 kg·m²).
std::vector<Matrix> massMatrixDerivatives(const World& world, const State& s0) {
  const double h = 1e-5;
  std::vector<Matrix> dM;
  for (int k = 0; k < s0.getNQ(); ++k) {
    State s = s0;
    Matrix Mp, Mm;
    s.updQ()[k] = s0.getQ()[k] + h;
    world.system().realize(s, Stage::Position);
    world.matter().calcM(s, Mp);
    s.updQ()[k] = s0.getQ()[k] - h;
    world.system().realize(s, Stage::Position);
    world.matter().calcM(s, Mm);
    dM.push_back((Mp - Mm) / (2 * h));
  }
  return dM;
}

TEST(DynamicsTerms, CoriolisEqualsChristoffelTermOfTheMassMatrix) {
  World world(freeWorld(true), nullptr, {0.35, 0.0});
  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 5; ++trial) {
    State s = world.restState();
    randomState(world, rng, s);
    expectQDotIsU(s);
    const int n = s.getNU();
    const Vector& u = s.getU();

    // Simbody: inverse dynamics with no applied force and u̇ = 0 gives C(q, u).
    Vector residual;
    world.matter().calcResidualForceIgnoringConstraints(
        s, Vector(n, Real(0)), Vector_<SpatialVec>(world.matter().getNumBodies(), SpatialVec(Vec3(0), Vec3(0))),
        Vector(n, Real(0)), residual);

    // Definition: C_i = Σ_jk Γ_ijk u_j u_k, Γ_ijk = ½(∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i).
    const std::vector<Matrix> dM = massMatrixDerivatives(world, s);
    Vector C(n, Real(0));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
          C[i] += 0.5 * (dM[k](i, j) + dM[j](i, k) - dM[i](j, k)) * u[j] * u[k];

    // The test must be able to see a wrong C: the term is not negligible.
    ASSERT_GT(C.normInf(), 1e-3) << "state " << trial;
    // FD error of C: |u|² · n² · 1e-11 ≈ 2e-9; allow 1e-7 N·m.
    for (int i = 0; i < n; ++i)
      EXPECT_NEAR(residual[i], C[i], 1e-7 + 1e-6 * C.normInf()) << "state " << trial << " mobility " << i;

    // calcCoriolisTorque reports −C on the three arm mobilities.
    const ArmAngles cor = calcCoriolisTorque(world.matter(), world.body(), s);
    const auto ux = world.body().armUIndices(s);
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(cor[j], -C[ux[j]], 1e-7 + 1e-6 * C.normInf()) << "state " << trial << " joint " << j;
  }
}

/// Gravitational potential energy from its definition, V = Σ_b m_b g z_b,
/// with z_b the height of body b's mass centre [J].
double gravityPotential(const World& world, const State& s) {
  double V = 0;
  for (MobilizedBodyIndex b : world.body().bodies()) {
    const MobilizedBody& mb = world.matter().getMobilizedBody(b);
    V += mb.getBodyMass(s) * world.parameters().gravityAcceleration *
         mb.findMassCenterLocationInGround(s)[2];
  }
  return V;
}

/// Energy of the hand's springs from their definition, ½ k (q − q_rest)² [J].
double springPotential(const World& world, const State& s) {
  const ArmHand& body = world.body();
  const HandParameters& h = body.hand();
  double E = 0;
  for (int k = 0; k < 2; ++k) E += 0.5 * h.wristStiffness * square(body.palm().getOneQ(s, k));
  for (std::size_t d = 0; d < h.digits.size(); ++d) {
    const DigitParameters& g = h.digits[d];
    E += 0.5 * g.baseStiffness * square(body.proximal(d).getOneQ(s, 0) - g.restBase);
    E += 0.5 * g.distalStiffness * square(body.distal(d).getOneQ(s, 0) - g.restDistal);
  }
  return E;
}

TEST(DynamicsTerms, GravityTorqueIsMinusGradientOfGravitationalEnergy) {
  // Two references for V(q): (1) the definition Σ m g z_com over the body's
  // bodies; (2) the system's own total potential energy minus the hand
  // springs' energy (½k(q−q_rest)², from the parameters). With stops and
  // contact off the springs are the only other energy store, so (2) is
  // gravity's energy as Simbody accounts it. The arm joints carry no springs,
  // but a spring's energy does not depend on arm q either way; subtracting it
  // keeps the comparison honest rather than relying on that.
  World world(freeWorld(true), nullptr, {0.35, 0.0});
  ASSERT_NE(world.gravity(), nullptr);
  std::mt19937 rng(7);
  const double h = 1e-6;  // central differences: error ~h²·V''' ≈ 1e-12, roundoff ~1e-16·V/h ≈ 1e-10
  for (int trial = 0; trial < 5; ++trial) {
    State s = world.restState();
    randomState(world, rng, s);
    const ArmAngles tau = calcGravityTorque(world.matter(), world.gravity(), world.body(), s);
    const ArmAngles q0 = world.body().armAngles(s);
    double tauNorm = 0;
    for (int j = 0; j < 3; ++j) tauNorm = std::max(tauNorm, std::abs(tau[j]));
    ASSERT_GT(tauNorm, 0.1) << "gravity torque should not vanish at a random posture";
    for (int j = 0; j < 3; ++j) {
      double Vdef[2], Vsys[2];
      for (int side = 0; side < 2; ++side) {
        State sp = s;
        ArmAngles q = q0;
        q[j] += side == 0 ? h : -h;
        world.body().setArmAngles(sp, q);
        world.system().realize(sp, Stage::Dynamics);
        Vdef[side] = gravityPotential(world, sp);
        Vsys[side] = world.system().calcPotentialEnergy(sp) - springPotential(world, sp);
      }
      const double gradDef = (Vdef[0] - Vdef[1]) / (2 * h);
      const double gradSys = (Vsys[0] - Vsys[1]) / (2 * h);
      EXPECT_NEAR(tau[j], -gradDef, 1e-6) << "state " << trial << " joint " << j;
      EXPECT_NEAR(tau[j], -gradSys, 1e-6) << "state " << trial << " joint " << j;
    }
  }
}

TEST(DynamicsTerms, GravityTorqueIsZeroWithoutGravity) {
  World world(freeWorld(false), nullptr, {0.35, 0.0});
  EXPECT_EQ(world.gravity(), nullptr);
  State s = world.restState();
  const ArmAngles tau = calcGravityTorque(world.matter(), world.gravity(), world.body(), s);
  for (double t : tau) EXPECT_EQ(t, 0.0);
}

}  // namespace
}  // namespace causact
