// Door mechanics against analytic references: the closing torque is −k·φ (and
// gravity exerts none about the vertical hinge), the closed stop resists
// opening toward the agent, and a push forward opens it.
#include <gtest/gtest.h>

#include <cmath>

#include "objects/door.h"
#include "tests/objects/object_test_world.h"

namespace causact {
namespace {

using test::ObjectTestWorld;

double calcHingeForce(ObjectTestWorld& world, const Door& door, SimTK::State& state, double phi) {
  const SimTK::MobilizedBody& panel = world.matter.getMobilizedBody(door.movingBody());
  panel.setOneQ(state, 0, phi);
  panel.setOneU(state, 0, 0.0);
  world.system.realize(state, SimTK::Stage::Acceleration);
  SimTK::Vector f;
  world.matter.multiplyByM(state, state.getUDot(), f);
  return f[panel.getFirstUIndex(state)];
}

TEST(DoorTest, ClosingTorqueIsStiffnessTimesAngleWithGravity) {
  Door door;
  ObjectTestWorld world(&door);
  SimTK::State state = world.makeRestState();
  const double k = door.params().stiffness;
  for (double phi : {0.05, 0.4, 1.0, 1.7}) {
    EXPECT_NEAR(calcHingeForce(world, door, state, phi), -k * phi, 1e-9) << phi;
    EXPECT_NEAR(door.displacement(state), phi, 1e-15);
  }
}

TEST(DoorTest, ClosedStopResistsOpeningTowardTheAgent) {
  Door door;
  ObjectTestWorld world(&door);
  SimTK::State state = world.makeRestState();
  const DoorParams& p = door.params();
  const double phi = -0.05;  // swung toward the agent, past the closed stop
  EXPECT_NEAR(calcHingeForce(world, door, state, phi), -(p.stiffness + p.stopStiffness) * phi, 1e-9);
  const double beyond = p.openStop + 0.05;  // past fully open
  EXPECT_NEAR(calcHingeForce(world, door, state, beyond),
              -p.stiffness * beyond - p.stopStiffness * 0.05, 1e-9);
}

TEST(DoorTest, ForwardPushOpensAgainstTheSpring) {
  Door door;
  ObjectTestWorld world(&door);
  const DoorParams& p = door.params();
  const double force = 2.0;  // [N] forward at the free edge, mid-height
  const SimTK::MobilizedBody& panel = world.matter.getMobilizedBody(door.movingBody());
  SimTK::Force::ConstantForce(world.forces, panel,
                              SimTK::Vec3(-p.panelThickness / 2, -p.panelWidth, p.panelHeight / 2),
                              SimTK::Vec3(force, 0, 0));
  SimTK::State state = world.makeRestState();
  world.simulate(state, 3.0, 0.5, 1e-8);
  const double phi = door.displacement(state);
  // a force fixed along +x at the free edge's front face, r = R_z(φ)·(−t/2, −w),
  // has the hinge moment F·(w·cos φ + (t/2)·sin φ), which balances k·φ
  EXPECT_GT(phi, 0.0);
  const double moment = force * (p.panelWidth * std::cos(phi) + p.panelThickness / 2 * std::sin(phi));
  EXPECT_NEAR(p.stiffness * phi, moment, 1e-3 * force * p.panelWidth);
}

}  // namespace
}  // namespace causact
