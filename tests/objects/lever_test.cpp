// Lever mechanics against analytic references: the restoring torque is k·θ,
// static equilibrium under a known torque balances k·θ against gravity's
// m·g·(L/2)·sin θ, and the compliant stop holds it near ±70°.
#include <gtest/gtest.h>

#include <cmath>

#include "objects/lever.h"
#include "tests/objects/object_test_world.h"

namespace causact {
namespace {

using test::ObjectTestWorld;

/// Generalized force on the lever's pin at angle θ, u = 0: f = M·u̇.
double calcPinForce(ObjectTestWorld& world, const Lever& lever, SimTK::State& state,
                    double theta) {
  const SimTK::MobilizedBody& bar = world.matter.getMobilizedBody(lever.movingBody());
  bar.setOneQ(state, 0, theta);
  bar.setOneU(state, 0, 0.0);
  world.system.realize(state, SimTK::Stage::Acceleration);
  SimTK::Vector f;
  world.matter.multiplyByM(state, state.getUDot(), f);
  return f[bar.getFirstUIndex(state)];
}

TEST(LeverTest, RestoringTorqueIsStiffnessTimesAngle) {
  Lever lever;
  ObjectTestWorld world(&lever, {0.4, 0.0}, /*withGravity=*/false);
  SimTK::State state = world.makeRestState();
  const double k = lever.params().stiffness;
  for (double theta : {-1.1, -0.4, 0.05, 0.3, 0.9, 1.2}) {
    EXPECT_NEAR(calcPinForce(world, lever, state, theta), -k * theta, 1e-9) << theta;
    EXPECT_NEAR(lever.displacement(state), std::abs(theta), 1e-15);
  }
}

TEST(LeverTest, RestoringTorqueWithGravityMatchesAnalyticToppling) {
  Lever lever;
  ObjectTestWorld world(&lever);
  SimTK::State state = world.makeRestState();
  const LeverParams& p = lever.params();
  const double m = p.density * p.barWidth * p.barWidth * p.barLength;  // solid bar [kg]
  const double lc = p.barLength / 2;                                    // pivot to COM [m]
  for (double theta : {-0.8, 0.25, 1.0}) {
    const double expected = -p.stiffness * theta + m * ObjectTestWorld::kGravity * lc * std::sin(theta);
    EXPECT_NEAR(calcPinForce(world, lever, state, theta), expected, 1e-9) << theta;
  }
  // the spring dominates gravity's toppling stiffness m·g·lc by > 10×
  EXPECT_GT(p.stiffness, 10 * m * ObjectTestWorld::kGravity * lc);
}

TEST(LeverTest, StaticEquilibriumUnderKnownTorque) {
  Lever lever;
  ObjectTestWorld world(&lever);
  const double tau = 0.4;  // [N·m], about W +y
  SimTK::Force::MobilityConstantForce(world.forces,
                                      world.matter.getMobilizedBody(lever.movingBody()), 0, tau);
  SimTK::State state = world.makeRestState();
  world.simulate(state, 3.0, 0.5, 1e-8);
  const LeverParams& p = lever.params();
  const double m = p.density * p.barWidth * p.barWidth * p.barLength;
  const double theta = lever.calcAngle(state);
  const double residual = p.stiffness * theta - m * ObjectTestWorld::kGravity * p.barLength / 2 * std::sin(theta) - tau;
  EXPECT_GT(theta, 0.0);  // tip forward
  EXPECT_NEAR(residual, 0.0, 1e-3 * tau);
  EXPECT_NEAR(theta, tau / p.stiffness, 0.05 * tau / p.stiffness);  // Hooke to within gravity's few %
}

TEST(LeverTest, CompliantStopHoldsNearSeventyDegrees) {
  Lever lever;
  ObjectTestWorld world(&lever);
  const double tau = -3.0;  // [N·m]: the spring alone would reach −2 rad
  SimTK::Force::MobilityConstantForce(world.forces,
                                      world.matter.getMobilizedBody(lever.movingBody()), 0, tau);
  SimTK::State state = world.makeRestState();
  world.simulate(state, 3.0, 0.5, 1e-8);
  const double theta = lever.calcAngle(state);
  EXPECT_LT(theta, -lever.params().stopAngle);
  EXPECT_GT(theta, -lever.params().stopAngle - 0.1);
}

}  // namespace
}  // namespace causact
