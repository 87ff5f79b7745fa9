// One typed suite over the articulated objects (SceneObject interface): reset
// brings the object to rest, rest is an equilibrium with no event, an external push
// with no hand in the world is recognised as the afforded event, a light push is
// not, and the spring brings it back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "objects/action_recognition.h"
#include "objects/door.h"
#include "objects/lever.h"
#include "objects/squash_plates.h"
#include "tests/objects/object_test_world.h"

namespace causact {
namespace {

using test::ObjectTestWorld;
using test::PulseForce;

/// Where and how hard each object is pushed (station in the moving body's frame).
template <class T>
struct PushSpec;

template <>
struct PushSpec<Lever> {
  static SimTK::Vec3 station(const Lever& o) { return {0, 0, o.params().barLength}; }  // tip
  static SimTK::Vec3 direction() { return {1, 0, 0}; }  // forward
  static constexpr double kStrong = 5.0;                // [N] ≈ 30°
  static constexpr double kLight = 0.3;                 // [N] ≈ 2°
  static constexpr double kPose = 0.3;                  // a bend [rad]
};

template <>
struct PushSpec<Door> {
  static SimTK::Vec3 station(const Door& o) {  // front face, near the free edge
    const DoorParams& p = o.params();
    return {-p.panelThickness / 2, -0.9 * p.panelWidth, p.panelHeight / 2};
  }
  static SimTK::Vec3 direction() { return {1, 0, 0}; }
  static constexpr double kStrong = 3.0;  // [N] ≈ 37°
  static constexpr double kLight = 0.15;  // [N] ≈ 2°
  static constexpr double kPose = 0.4;    // open [rad]
};

template <>
struct PushSpec<SquashPlates> {
  static SimTK::Vec3 station(const SquashPlates& o) {  // top face centre
    return {0, 0, o.params().plateThickness / 2};
  }
  static SimTK::Vec3 direction() { return {0, 0, -1}; }  // down
  static constexpr double kStrong = 6.0;                  // [N] ≈ 40 mm
  static constexpr double kLight = 0.3;                   // [N] ≈ 2 mm
  static constexpr double kPose = -0.02;                  // slider length: squashed 2 cm [m]
};

template <class T>
class ArticulatedObjectTest : public ::testing::Test {
 protected:
  /// Samples of a 1.5 s trial with a pulse of `magnitude` [N] from 0.05 to 0.65 s.
  std::vector<DisplacementSample> runPush(double magnitude) {
    T object;
    ObjectTestWorld world(&object);
    const SimTK::MobilizedBody& body = world.matter.getMobilizedBody(object.movingBody());
    SimTK::Force::Custom(world.forces,
                         new PulseForce(body, PushSpec<T>::station(object),
                                        magnitude * PushSpec<T>::direction(), 0.05, 0.65, 0.1));
    SimTK::State state = world.makeRestState();
    return world.simulate(state, 1.5, 0.005);
  }
  static double finalDisplacement(const std::vector<DisplacementSample>& s) {
    return s.back().displacement;
  }
};

using ArticulatedObjects = ::testing::Types<Lever, Door, SquashPlates>;
TYPED_TEST_SUITE(ArticulatedObjectTest, ArticulatedObjects);

TYPED_TEST(ArticulatedObjectTest, ExposesBodiesAndReferencePoint) {
  TypeParam object;
  EXPECT_TRUE(object.bodies().empty());
  ObjectTestWorld world(&object, {0.3, -0.05});
  const SimTK::State state = world.makeRestState();
  const auto bodies = object.bodies();
  EXPECT_EQ(bodies.size(), 2u);
  EXPECT_TRUE(object.movingBody().isValid());
  EXPECT_NE(std::find(bodies.begin(), bodies.end(), object.movingBody()), bodies.end());
  const SimTK::Vec3 p = object.referencePoint(state);
  EXPECT_NEAR(p[0], 0.3, 1e-12);
  EXPECT_NEAR(p[1], -0.05, 1e-12);
  EXPECT_GT(p[2], 0.03);
  EXPECT_LT(p[2], 0.15);
  ASSERT_TRUE(object.affordedEvent().has_value());
}

// The coordinate poses the object (what `scene --trial` draws from a record): the pushed
// station moves the way the push moves it, the event's magnitude is |q|, the sign survives.
TYPED_TEST(ArticulatedObjectTest, CoordinatePosesTheObjectAndKeepsItsSign) {
  TypeParam object;
  ObjectTestWorld world(&object);
  SimTK::State state = world.makeRestState();
  const SimTK::MobilizedBody& body = world.matter.getMobilizedBody(object.movingBody());
  const SimTK::Vec3 station = PushSpec<TypeParam>::station(object);
  world.system.realize(state, SimTK::Stage::Position);
  EXPECT_EQ(object.coordinate(state), 0.0);
  const SimTK::Vec3 atRest = body.findStationLocationInGround(state, station);
  const double q = PushSpec<TypeParam>::kPose;
  object.setCoordinate(state, q);
  world.system.realize(state, SimTK::Stage::Velocity);
  EXPECT_EQ(object.coordinate(state), q);
  EXPECT_NEAR(object.displacement(state), std::abs(q), 1e-15);
  EXPECT_EQ(object.displacementRate(state), 0.0);
  const SimTK::Vec3 posed = body.findStationLocationInGround(state, station);
  EXPECT_GT(dot(posed - atRest, PushSpec<TypeParam>::direction()), 0.01);  // [m]
  object.setCoordinate(state, -q);
  world.system.realize(state, SimTK::Stage::Position);
  EXPECT_EQ(object.coordinate(state), -q);
}

// Reset returns a posed, moving object to rest: q = 0, q̇ = 0, no displacement.
TYPED_TEST(ArticulatedObjectTest, ResetReturnsToRest) {
  TypeParam object;
  ObjectTestWorld world(&object);
  SimTK::State state = world.makeRestState();
  const SimTK::MobilizedBody& body = world.matter.getMobilizedBody(object.movingBody());
  object.setCoordinate(state, PushSpec<TypeParam>::kPose);
  body.setOneU(state, 0, 0.7);
  world.system.realize(state, SimTK::Stage::Velocity);
  ASSERT_NE(object.displacement(state), 0.0);
  ASSERT_NE(object.displacementRate(state), 0.0);
  object.resetState(state);
  world.system.realize(state, SimTK::Stage::Velocity);
  EXPECT_EQ(object.coordinate(state), 0.0);
  EXPECT_EQ(body.getOneU(state, 0), 0.0);
  EXPECT_EQ(object.displacement(state), 0.0);
  EXPECT_EQ(object.displacementRate(state), 0.0);
}

// displacementRate() is the time derivative of displacement(): against a central
// difference along q̇ on both sides of rest (the lever's |θ| flips the rate's sign).
TYPED_TEST(ArticulatedObjectTest, DisplacementRateIsTheDerivativeOfDisplacement) {
  TypeParam object;
  ObjectTestWorld world(&object);
  SimTK::State state = world.makeRestState();
  const SimTK::MobilizedBody& body = world.matter.getMobilizedBody(object.movingBody());
  const double u = 0.7, h = 1e-6;  // q̇ [rad/s] or [m/s], step [s]
  for (double q : {PushSpec<TypeParam>::kPose, -PushSpec<TypeParam>::kPose}) {
    auto displacementAt = [&](double qAt) {
      object.setCoordinate(state, qAt);
      world.system.realize(state, SimTK::Stage::Position);
      return object.displacement(state);
    };
    const double expected = (displacementAt(q + u * h) - displacementAt(q - u * h)) / (2 * h);
    object.setCoordinate(state, q);
    body.setOneU(state, 0, u);
    world.system.realize(state, SimTK::Stage::Velocity);
    EXPECT_NEAR(object.displacementRate(state), expected, 1e-6) << q;
    EXPECT_EQ(std::abs(object.displacementRate(state)), u) << q;
  }
}

// The object refuses to be read before it is added, and to be added twice.
TYPED_TEST(ArticulatedObjectTest, MustBeAddedOnceBeforeUse) {
  TypeParam object;
  SimTK::State unadded;
  EXPECT_THROW(object.coordinate(unadded), std::logic_error);
  EXPECT_THROW(object.resetState(unadded), std::logic_error);
  EXPECT_FALSE(object.movingBody().isValid());
  ObjectTestWorld world(&object);
  EXPECT_THROW(object.addTo(world.matter, world.forces, {0.35, 0.1},
                            ObjectContext{world.worldClique, test::testMaterial()}),
               std::logic_error);
}

TYPED_TEST(ArticulatedObjectTest, RestIsAnEquilibriumAndNoEvent) {
  TypeParam object;
  ObjectTestWorld world(&object);
  SimTK::State state = world.makeRestState();
  EXPECT_EQ(object.displacement(state), 0.0);
  const auto samples = world.simulate(state, 1.0, 0.01);
  double maxAbs = 0;
  for (const auto& s : samples) maxAbs = std::max(maxAbs, std::abs(s.displacement));
  EXPECT_LT(maxAbs, 1e-9);  // [rad] or [m]
  world.system.realize(state, SimTK::Stage::Velocity);
  EXPECT_LT(std::abs(object.displacementRate(state)), 1e-9);
  const EventReport r = recognizeEvent(object.affordedEvent(), samples);
  EXPECT_FALSE(r.event.has_value());
  EXPECT_EQ(r.score, 0.0);
}

TYPED_TEST(ArticulatedObjectTest, ExternalPushIsRecognisedAndSpringRestores) {
  const auto samples = this->runPush(PushSpec<TypeParam>::kStrong);
  const EventReport r = recognizeEvent(TypeParam().affordedEvent(), samples);
  ASSERT_TRUE(r.event.has_value());
  EXPECT_EQ(*r.event, *TypeParam().affordedEvent());
  EXPECT_GT(r.score, 0.0);
  EXPECT_LE(r.score, 1.0);
  EXPECT_GT(r.timeOfEvent, 0.05);
  EXPECT_LT(r.timeOfEvent, 0.65);
  // 0.85 s after the push ends the spring has brought it (nearly) back to rest
  EXPECT_LT(std::abs(this->finalDisplacement(samples)), 0.05 * r.peak);
}

TYPED_TEST(ArticulatedObjectTest, LightPushIsNotAnEvent) {
  const auto samples = this->runPush(PushSpec<TypeParam>::kLight);
  const EventReport r = recognizeEvent(TypeParam().affordedEvent(), samples);
  const double threshold = ActionRecognitionParams().threshold(*TypeParam().affordedEvent());
  EXPECT_GT(r.peak, 0.02 * threshold);  // it did move
  EXPECT_LT(r.peak, 0.5 * threshold);
  EXPECT_FALSE(r.event.has_value());
  EXPECT_EQ(r.score, 0.0);
}

}  // namespace
}  // namespace causact
