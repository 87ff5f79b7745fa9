// The cylinder is rigid and its contact mesh is tracked and fine enough: a 6 mm
// rigid sphere pressed into it by a known force comes to rest where the contact
// force read from CompliantContactSubsystem balances that force, with several
// elastic-foundation springs in the patch.
#include <gtest/gtest.h>

#include <cmath>

#include "objects/cylinder.h"
#include "tests/objects/object_test_world.h"

namespace causact {
namespace {

using test::ObjectTestWorld;

constexpr double kProbeRadius = 0.006;  // [m], like a taxel
constexpr double kProbeMass = 0.02;     // [kg]

struct ProbeResult {
  SimTK::Vec3 force_G{0.0};  ///< total contact force on the probe, in Ground [N]
  int springs = 0;      ///< elastic-foundation elements in contact
  int contacts = 0;     ///< contact forces reported
};

/// A sphere on a Slider along `axis_G` starting at `start_G`, pushed along the
/// axis by `push` [N] into the cylinder at `at`; integrated with CPodes for 1 s.
ProbeResult pressProbe(const SimTK::Vec3& start_G, const SimTK::UnitVec3& axis_G, double push,
                       const TablePlacement& at, ObjectContactModel model) {
  using namespace SimTK;
  Cylinder cylinder;
  ObjectTestWorld world(&cylinder, at, true, model);
  Body::Rigid probeBody(MassProperties(kProbeMass, Vec3(0), UnitInertia::sphere(kProbeRadius)));
  probeBody.addContactSurface(Transform(), ContactSurface(ContactGeometry::Sphere(kProbeRadius),
                                                          test::testMaterial()));
  // the Slider moves along its F frame's x: point x at axis_G
  const Rotation R_GF(axis_G, XAxis);
  MobilizedBody::Slider probe(world.matter.updGround(), Transform(R_GF, start_G), probeBody,
                              Transform(R_GF, Vec3(0)));
  Force::MobilityConstantForce(world.forces, probe, 0, push);
  State state = world.makeRestState();

  CPodesIntegrator integ(world.system);
  integ.setAccuracy(1e-5);
  TimeStepper stepper(world.system, integ);
  stepper.initialize(state);
  for (int k = 1; k <= 100; ++k) stepper.stepTo(0.01 * k);
  state = integ.getState();
  world.system.realize(state, Stage::Acceleration);
  EXPECT_LT(std::abs(probe.getOneU(state, 0)), 1e-4);  // at rest

  ProbeResult result;
  result.contacts = world.contact.getNumContactForces(state);
  for (int i = 0; i < result.contacts; ++i) {
    const ContactForce& cf = world.contact.getContactForce(state, i);
    const Contact& c = world.tracker.getActiveContacts(state).getContactById(cf.getContactId());
    const bool probeIsSurface2 =
        world.tracker.getMobilizedBody(c.getSurface2()).getMobilizedBodyIndex() ==
        probe.getMobilizedBodyIndex();
    const Vec3 f2 = cf.getForceOnSurface2()[1];
    result.force_G += probeIsSurface2 ? f2 : Vec3(-f2);
    ContactPatch patch;
    if (world.contact.calcContactPatchDetailsById(state, cf.getContactId(), patch))
      result.springs += patch.getNumDetails();
  }
  return result;
}

TEST(CylinderTest, IsRigidAndReportsNoEvent) {
  Cylinder cylinder;
  ObjectTestWorld world(&cylinder, {0.3, 0.2});
  SimTK::State state = world.makeRestState();
  EXPECT_FALSE(cylinder.affordedEvent().has_value());
  EXPECT_FALSE(cylinder.movingBody().isValid());
  EXPECT_EQ(state.getNU(), 0);  // welded: no degrees of freedom
  ASSERT_EQ(cylinder.bodies().size(), 1u);
  const SimTK::Vec3 p = cylinder.referencePoint(state);
  EXPECT_NEAR((p - SimTK::Vec3(0.3, 0.2, 0.07)).norm(), 0.0, 1e-12);
  EXPECT_EQ(cylinder.displacement(state), 0.0);
}

const ObjectContactModel kModels[] = {ObjectContactModel::Hertz,
                                      ObjectContactModel::ElasticFoundation};

TEST(CylinderTest, SidePushIsBalancedByContactInBothModels) {
  const TablePlacement at{0.35, 0.1};
  const double r = CylinderParams().radius, push = 2.0;  // [N]
  // approach along +x at several heights and off-centre positions
  for (ObjectContactModel model : kModels)
  for (const SimTK::Vec3& offset : {SimTK::Vec3(0, 0, 0.07), SimTK::Vec3(0, 0.011, 0.03),
                                   SimTK::Vec3(0, -0.017, 0.121)}) {
    const double y = offset[1];
    const double xSurface = at.x - std::sqrt(r * r - y * y);
    const SimTK::Vec3 start(xSurface - kProbeRadius - 0.001, at.y + y, offset[2]);
    const ProbeResult res = pressProbe(start, SimTK::UnitVec3(SimTK::XAxis), push, at, model);
    ASSERT_GE(res.contacts, 1) << offset;
    // the slider carries no x reaction: the contact force's x balances the push
    EXPECT_NEAR(res.force_G[0], -push, 0.03 * push) << offset;
    // the force is (nearly) normal to the surface: along the cylinder's radius
    const SimTK::Vec3 radial(-std::sqrt(r * r - y * y), y, 0);
    const SimTK::Vec3 normalDir = radial / radial.norm();
    EXPECT_GT(SimTK::dot(res.force_G, normalDir), 0.97 * res.force_G.norm()) << offset;
    if (model == ObjectContactModel::ElasticFoundation) {
      EXPECT_GE(res.springs, 3) << offset;
    }
  }
}

TEST(CylinderTest, TopPushIsBalancedByContactInBothModels) {
  const TablePlacement at{0.35, 0.1};
  const double h = CylinderParams().height, push = 1.5;  // [N] down, plus the probe's weight
  const SimTK::Vec3 start(at.x + 0.013, at.y - 0.004, h + kProbeRadius + 0.001);
  for (ObjectContactModel model : kModels) {
    const ProbeResult res = pressProbe(start, SimTK::UnitVec3(-SimTK::ZAxis), push, at, model);
    ASSERT_GE(res.contacts, 1);
    const double load = push + kProbeMass * ObjectTestWorld::kGravity;
    EXPECT_NEAR(res.force_G[2], load, 0.03 * load);
    if (model == ObjectContactModel::ElasticFoundation) {
      EXPECT_GE(res.springs, 3);
    }
  }
}

}  // namespace
}  // namespace causact
