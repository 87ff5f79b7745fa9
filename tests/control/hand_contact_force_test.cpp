// HandContactForce against the reference it replaces: Simbody's contact tracker
// and CompliantContactSubsystem (Hertz circular contact) pairing the same
// spheres with the same surfaces. On the same states, with the hand pressed
// into every object and the table and moving, both must give the same
// accelerations, the same potential energy and the same taxel readings.
#include <gtest/gtest.h>

#include <cmath>

#include "biomech/arm_kinematics.h"
#include "control/hand_contact_force.h"
#include "control/world.h"
#include "objects/object_catalog.h"

namespace causact {
namespace {

using namespace SimTK;

struct Comparison {
  int statesWithContact = 0;
  int contacts = 0;
  int slipping = 0;       ///< contacts whose tangential force is > 1 % of the normal
  double maxForce = 0;    ///< largest contact force seen [N]
};

/// Poses the arm so the palm centre is at each of `palmTargets` with all
/// mobilities moving, and compares the two contact implementations.
Comparison compare(const std::string& object, const TablePlacement& at,
                   const std::vector<Vec3>& palmTargets) {
  WorldParameters own, reference;
  reference.handContact = SphereContactTracking::Simbody;
  const auto make = [&](const WorldParameters& p) {
    return std::make_unique<World>(p, object.empty() ? nullptr : makeObject(object), at);
  };
  const auto a = make(own), b = make(reference);
  EXPECT_EQ(a->matter().getNumBodies(), b->matter().getNumBodies());
  Comparison out;
  int k = 0;
  for (const Vec3& target : palmTargets) {
    const auto q = solvePalmCentre(a->body().arm(), a->body().hand(),
                                   {target[0], target[1], target[2]});
    if (!q) continue;
    State sa = a->restState();
    a->body().setArmAngles(sa, *q);
    for (int i = 0; i < sa.getNU(); ++i) sa.updU()[i] = 0.4 * std::sin(1.7 * i + 0.9 * k);
    ++k;
    State sb = b->restState();
    if (sa.getNQ() != sb.getNQ() || sa.getNU() != sb.getNU()) {
      ADD_FAILURE() << "the two worlds' states differ in layout";
      return out;
    }
    sb.updQ() = sa.getQ();
    sb.updU() = sa.getU();
    a->system().realize(sa, Stage::Acceleration);
    b->system().realize(sb, Stage::Acceleration);

    const std::vector<SphereContact> contacts = a->bodyContacts().contacts(sa);
    if (contacts.empty()) continue;
    ++out.statesWithContact;
    out.contacts += static_cast<int>(contacts.size());
    for (const SphereContact& c : contacts) {
      const Vec3 n = (c.centre - c.point).normalize();
      const double normal = dot(c.force, n);
      const double tangential = (c.force - normal * n).norm();
      if (tangential > 0.01 * normal) ++out.slipping;
      out.maxForce = std::max(out.maxForce, c.force.norm());
    }

    const Vector& udotA = sa.getUDot();
    const Vector& udotB = sb.getUDot();
    double scale = 1;
    for (int i = 0; i < udotB.size(); ++i) scale = std::max(scale, std::abs(udotB[i]));
    for (int i = 0; i < udotA.size(); ++i)
      EXPECT_NEAR(udotA[i], udotB[i], 1e-9 * scale) << object << " u" << i << " at " << target;
    const double peA = a->system().calcPotentialEnergy(sa);
    const double peB = b->system().calcPotentialEnergy(sb);
    EXPECT_NEAR(peA, peB, 1e-9 * std::max(1.0, std::abs(peB))) << object << " at " << target;

    const auto target_bodies = a->object() ? a->object()->bodies()
                                           : std::vector<MobilizedBodyIndex>{};
    for (bool onlyTarget : {false, true}) {
      const TactileFrame fa = a->taxels().read(sa, onlyTarget ? &target_bodies : nullptr);
      const TactileFrame fb = b->taxels().read(sb, onlyTarget ? &target_bodies : nullptr);
      EXPECT_EQ(fa.taxelForce.size(), fb.taxelForce.size());
      if (fa.taxelForce.size() != fb.taxelForce.size()) return out;
      for (std::size_t i = 0; i < fa.taxelForce.size(); ++i)
        EXPECT_NEAR(fa.taxelForce[i], fb.taxelForce[i], 1e-9 * std::max(1.0, fb.taxelForce[i]))
            << object << " taxel " << i << " at " << target;
      for (std::size_t r = 0; r < fa.regionPush.size(); ++r)
        for (int j = 0; j < 3; ++j)
          EXPECT_NEAR(fa.regionPush[r][j], fb.regionPush[r][j],
                      1e-9 * std::max(1.0, std::abs(fb.regionPush[r][j])))
              << object << " region " << r << " at " << target;
    }
  }
  return out;
}

/// Palm-centre targets on a grid around `centre` [m].
std::vector<Vec3> gridAround(const Vec3& centre, std::initializer_list<double> dxy,
                             std::initializer_list<double> dz) {
  std::vector<Vec3> out;
  for (double dx : dxy)
    for (double dy : dxy)
      for (double z : dz) out.push_back(centre + Vec3(dx, dy, z));
  return out;
}

TEST(HandContactForce, MatchesSimbodysCompliantContactOnEveryObject) {
  const TablePlacement at{0.36, 0.08};
  for (const std::string& name : objectNames()) {
    SCOPED_TRACE(name);
    World probe(WorldParameters{}, makeObject(name), at);
    const State s = probe.restState();
    probe.system().realize(s, Stage::Position);
    const Vec3 ref = probe.object()->referencePoint(s);
    const Comparison c =
        compare(name, at, gridAround(ref, {-0.06, -0.03, 0.0, 0.03, 0.06}, {-0.03, 0.0, 0.03}));
    // the grid must really press the hand into the object, with friction at work
    EXPECT_GE(c.statesWithContact, 5) << name;
    EXPECT_GE(c.contacts, 20) << name;
    EXPECT_GE(c.slipping, 5) << name;
    EXPECT_GT(c.maxForce, 1.0) << name;
  }
}

TEST(HandContactForce, MatchesSimbodysCompliantContactOnTheTable) {
  const Comparison c = compare("", {0.35, 0.1},
                               gridAround(Vec3(0.35, 0.1, 0), {-0.05, 0.0, 0.05}, {0.0, 0.01, 0.02}));
  EXPECT_GE(c.statesWithContact, 5);
  EXPECT_GE(c.slipping, 5);
  EXPECT_GT(c.maxForce, 1.0);
}

TEST(HandContactForce, RefusesSurfacesItCannotMeet) {
  WorldParameters params;
  params.objectContact = ObjectContactModel::ElasticFoundation;  // meshes: Simbody pairs them
  World meshes(params, makeObject("cylinder"), {0.35, 0.1});
  EXPECT_GE(meshes.body().surfaces().front().ordinal, 0);  // the spheres are Simbody surfaces

  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  ArmHand body;
  body.addTo(matter, forces, ContactSurface::createNewContactClique(), {},
             SphereContactTracking::HandContactForce);
  matter.Ground().updBody().addContactSurface(
      Transform(), ContactSurface(ContactGeometry::Ellipsoid(Vec3(0.1, 0.2, 0.3)),
                                  ContactMaterial(1e6, 0.5, 0.5, 0.4)));
  EXPECT_THROW(HandContactForce(matter, body, 0.01), std::invalid_argument);
}

}  // namespace
}  // namespace causact
