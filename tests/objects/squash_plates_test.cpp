// Squash plates against Hooke's law: the static compression under a known load
// is F/k, the rest gap is 0.08 m with the top plate's weight, and the
// compression stop holds under an excessive load.
#include <gtest/gtest.h>

#include <cmath>

#include "objects/squash_plates.h"
#include "tests/objects/object_test_world.h"

namespace causact {
namespace {

using test::ObjectTestWorld;

double compressUnder(double load, SquashPlates& plates) {
  ObjectTestWorld world(&plates);
  const SimTK::MobilizedBody& top = world.matter.getMobilizedBody(plates.movingBody());
  SimTK::Force::ConstantForce(world.forces, top, SimTK::Vec3(0), SimTK::Vec3(0, 0, -load));
  SimTK::State state = world.makeRestState();
  world.simulate(state, 3.0, 0.5, 1e-8);
  return plates.displacement(state);
}

TEST(SquashPlatesTest, StaticCompressionFollowsHookesLaw) {
  for (double load : {0.5, 3.0, 7.5}) {  // [N], all within the 0.06 m stop
    SquashPlates plates;
    const double expected = load / plates.params().stiffness;
    EXPECT_NEAR(compressUnder(load, plates), expected, 0.02 * expected) << load;
  }
}

TEST(SquashPlatesTest, RestGapIncludesTheTopPlatesWeight) {
  SquashPlates plates;
  ObjectTestWorld world(&plates);
  SimTK::State state = world.makeRestState();
  const SquashPlatesParams& p = plates.params();
  const auto bodies = plates.bodies();
  const double zTop = world.matter.getMobilizedBody(plates.movingBody()).getBodyOriginLocation(state)[2];
  const double zBottom = world.matter.getMobilizedBody(bodies[0]).getBodyOriginLocation(state)[2];
  EXPECT_NEAR((zTop - p.plateThickness / 2) - (zBottom + p.plateThickness), p.restGap, 1e-12);
  // net generalized force at rest is zero: the spring carries the weight m·g
  world.system.realize(state, SimTK::Stage::Acceleration);
  EXPECT_NEAR(state.getUDot()[0], 0.0, 1e-12);
  const double m = p.density * p.plateSide * p.plateSide * p.plateThickness;
  EXPECT_NEAR(plates.calcTopPlateMass(), m, 1e-15);
  EXPECT_NEAR(world.matter.getMobilizedBody(plates.movingBody()).getBodyMass(state), m, 1e-12);
}

TEST(SquashPlatesTest, CompressionStopHoldsNearMaximum) {
  SquashPlates plates;
  const double load = 20.0;  // [N]: the spring alone would compress 0.13 m
  const double c = compressUnder(load, plates);
  EXPECT_GT(c, plates.params().maxCompression);
  EXPECT_LT(c, plates.params().maxCompression + 0.002);
}

}  // namespace
}  // namespace causact
