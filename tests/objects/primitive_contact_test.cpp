// Analytic Hertz contact with rounded bricks and capped cylinders.
#include "objects/primitive_contact.h"

#include <functional>

#include <gtest/gtest.h>

namespace causact {
namespace {

using namespace SimTK;

constexpr double kR = 0.0055;  // probe sphere radius [m]
constexpr double kRho = kPrimitiveEdgeRadius;

TEST(PrimitiveContact, BrickFaceIsAFlatPlane) {
  const Vec3 h(0.01, 0.02, 0.03);
  const double depth = 0.0004;
  const auto g = calcSphereBrickContact(h, Vec3(h[0] + kR - depth, 0.3 * h[1], -0.2 * h[2]), kR);
  EXPECT_NEAR(g.depth, depth, 1e-15);
  EXPECT_NEAR((Vec3(g.normal) - Vec3(1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(g.curvature1, 0.0);
  EXPECT_EQ(g.curvature2, 0.0);
  EXPECT_EQ(calcEffectiveRadius(g, kR), kR);
  EXPECT_NEAR(g.point[0], h[0], 1e-15);
}

TEST(PrimitiveContact, BrickCornerIsRoundedWithTheEdgeRadius) {
  const Vec3 h(0.01, 0.02, 0.03);
  const Vec3 coreCorner = h - Vec3(kRho);
  const UnitVec3 diag(1, 1, 1);
  const double gap = 0.001;  // separation between surfaces
  const Vec3 c = coreCorner + (kRho + kR + gap) * Vec3(diag);
  const auto g = calcSphereBrickContact(h, c, kR);
  EXPECT_NEAR(g.depth, -gap, 1e-14);
  EXPECT_NEAR((Vec3(g.normal) - Vec3(diag)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(g.curvature1, 1 / kRho, 1e-9);
  EXPECT_NEAR(g.curvature2, 1 / kRho, 1e-9);
  EXPECT_NEAR(calcEffectiveRadius(g, kR), kR * kRho / (kR + kRho), 1e-15);
}

TEST(PrimitiveContact, CentreInsideTheBoxPushesOutThroughTheNearestFace) {
  const Vec3 h(0.01, 0.02, 0.03);
  const auto g = calcSphereBrickContact(h, Vec3(0, 0.019, 0), kR);
  EXPECT_NEAR((Vec3(g.normal) - Vec3(0, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(g.depth, kR + 0.001, 1e-15);
}

TEST(PrimitiveContact, CylinderSideCapAndRim) {
  const double R = 0.03, depth = 0.0003;
  // side, below the cap: normal radial, singly curved with the cylinder radius
  const double a = 0.7;
  const Vec3 side(std::cos(a) * (R + kR - depth), std::sin(a) * (R + kR - depth), -0.05);
  auto g = calcSphereCylinderContact(R, side, kR);
  EXPECT_NEAR(g.depth, depth, 1e-15);
  EXPECT_NEAR((Vec3(g.normal) - Vec3(std::cos(a), std::sin(a), 0)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(g.curvature1, 1 / R, 1e-12);
  EXPECT_EQ(g.curvature2, 0.0);
  const double Rp = 1 / (1 / kR + 1 / R);
  EXPECT_NEAR(calcEffectiveRadius(g, kR), std::sqrt(Rp * kR), 1e-15);
  // cap: flat, normal up
  g = calcSphereCylinderContact(R, Vec3(0.01, -0.005, kR - depth), kR);
  EXPECT_NEAR(g.depth, depth, 1e-15);
  EXPECT_NEAR((Vec3(g.normal) - Vec3(0, 0, 1)).norm(), 0.0, 1e-15);
  EXPECT_EQ(g.curvature1, 0.0);
  EXPECT_EQ(g.curvature2, 0.0);
  // rim: 45° above the edge
  const UnitVec3 out(1, 0, 1);
  const Vec3 rimCore(R - kRho, 0, -kRho);
  g = calcSphereCylinderContact(R, rimCore + (kRho + kR - depth) * Vec3(out), kR);
  EXPECT_NEAR(g.depth, depth, 1e-14);
  EXPECT_NEAR((Vec3(g.normal) - Vec3(out)).norm(), 0.0, 1e-14);
  // across the fillet 1/ρ; around the axis, a torus's parallel: sin 45° over the
  // point's distance from the axis
  EXPECT_NEAR(g.curvature1, 1 / kRho, 1e-9);
  EXPECT_NEAR(g.curvature2, std::sqrt(0.5) / (R - kRho + kRho * std::sqrt(0.5)), 1e-9);
}

TEST(PrimitiveContact, DepthIsContinuousAcrossFaceEdgeAndCornerRegions) {
  const Vec3 h(0.01, 0.02, 0.03);
  // sweep a sphere centre along a path crossing face → edge → face regions
  double last = calcSphereBrickContact(h, Vec3(h[0] + kR, -0.03, 0.0), kR).depth;
  for (int i = 1; i <= 600; ++i) {
    const Vec3 c(h[0] + kR - 0.0002, -0.03 + 0.0001 * i, 0.028 + 0.00001 * i);
    const double d = calcSphereBrickContact(h, c, kR).depth;
    if (i > 1) {
      EXPECT_LT(std::abs(d - last), 2e-4) << i;
    }
    last = d;
  }
}

/// Hertz normal force ∝ √R_eff · depth^1.5 [relative units].
double hertzLoad(const PrimitiveContactGeometry& g, double r) {
  return std::sqrt(calcEffectiveRadius(g, r)) * std::pow(std::max(g.depth, 0.0), 1.5);
}

/// The largest relative change of the load between successive points of a path.
struct LoadSteps {
  double last = -1, maxJump = 0;
  void add(double load) {
    if (last >= 0) maxJump = std::max(maxJump, std::abs(load - last) / last);
    last = load;
  }
};

/// A sphere centre at distance `out` from a core edge, at path parameter a: for a < 0 on
/// the first face (its normal u), for 0 ≤ a ≤ π/2 round the fillet, for a > π/2 on the
/// second face (normal w); the (u, w) offset from the core edge [m].
Vec2 overTheFillet(double a, double out) {
  const double t = std::clamp(a, 0.0, Pi / 2);
  const double slide = (a - t) * out;  // on a face beyond the fillet
  return {out * std::cos(t) - (a > t ? slide : 0.0), out * std::sin(t) + (a < t ? slide : 0.0)};
}

/// A palm-sized sphere pressed at a constant depth and slid in small steps over face →
/// edge → face, and over an edge → corner → face: the load changes by little per step, with
/// no jump at a tangent line (the exact rounded box would step √R_eff by 36 % there), and
/// reaches the fillet's full curvature inside each region.
TEST(PrimitiveContact, LoadIsContinuousAcrossTangentLinesOfABrick) {
  const Vec3 h(0.005, 0.06, 0.07);  // the door panel's half-lengths
  const double r = 0.010, depth = 0.001, step = 2e-6;
  const Vec3 core = h - Vec3(kRho);
  const double out = kRho + r - depth;  // centre distance from the core
  double maxJump = 0, maxCurvature = 0;
  auto walk = [&](const std::function<Vec3(double)>& path, double from, double to) {
    LoadSteps steps;
    for (double a = from; a <= to; a += step / out) {
      const auto g = calcSphereBrickContact(h, path(a), r);
      EXPECT_NEAR(g.depth, depth, 1e-12);
      steps.add(hertzLoad(g, r));
      maxCurvature = std::max(maxCurvature, g.curvature1);
    }
    maxJump = std::max(maxJump, steps.maxJump);
  };
  // around the panel's top edge (x–z plane) at y = 0: face x → top face z
  walk([&](double a) {
    const Vec2 uw = overTheFillet(a, out);
    return Vec3(core[0] + uw[0], 0.0, core[2] + uw[1]);
  }, -0.3, Pi / 2 + 0.3);
  // along the top edge's 45° line into the corner, then round it onto the end face
  const double s2 = std::sqrt(0.5);
  walk([&](double a) {
    const double t = std::max(a, 0.0);
    return Vec3(core[0] + out * std::cos(t) * s2, core[1] + out * std::sin(t) + std::min(a, 0.0) * out,
                core[2] + out * std::cos(t) * s2);
  }, -0.3, Pi / 2);
  EXPECT_LT(maxJump, 2e-3);
  EXPECT_NEAR(maxCurvature, 1 / kRho, 1e-9);
}

/// The same over a capped cylinder's side → rim → cap.
TEST(PrimitiveContact, LoadIsContinuousAcrossTheRimOfACylinder) {
  const double R = 0.03, r = 0.010, depth = 0.001, step = 2e-6;
  const double out = kRho + r - depth;
  LoadSteps steps;
  for (double a = -0.3; a <= Pi / 2 + 0.3; a += step / out) {
    const Vec2 uw = overTheFillet(a, out);
    const auto g = calcSphereCylinderContact(R, Vec3(R - kRho + uw[0], 0.0, -kRho + uw[1]), r);
    EXPECT_NEAR(g.depth, depth, 1e-12);
    steps.add(hertzLoad(g, r));
  }
  EXPECT_LT(steps.maxJump, 2e-3);
}

/// The Hertz force on a brick face equals Simbody's own half-space–sphere
/// force at the same penetration (an independent implementation).
TEST(PrimitiveContact, BrickFaceForceEqualsHalfSpaceSphereForce) {
  auto forceAt = [](bool brick, double depth) {
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    ContactTrackerSubsystem tracker(system);
    CompliantContactSubsystem contact(system, tracker);
    addPrimitiveContactTrackers(tracker);
    const ContactMaterial mat(2e6, 0.5, 0.0, 0.0);
    if (brick)  // top face at z = 0
      matter.Ground().updBody().addContactSurface(
          Transform(Vec3(0, 0, -0.05)), ContactSurface(ContactGeometry::Brick(Vec3(0.05)), mat));
    else  // half-space occupying x > 0, rotated so it occupies z < 0
      matter.Ground().updBody().addContactSurface(
          Transform(Rotation(Pi / 2, YAxis), Vec3(0)),
          ContactSurface(ContactGeometry::HalfSpace(), mat));
    Body::Rigid ball(MassProperties(0.01, Vec3(0), UnitInertia::sphere(kR)));
    ball.addContactSurface(Transform(), ContactSurface(ContactGeometry::Sphere(kR), mat));
    MobilizedBody::Translation probe(matter.Ground(), Transform(), ball, Transform());
    State s = system.realizeTopology();
    probe.setQToFitTranslation(s, Vec3(0.001, 0.002, kR - depth));
    system.realize(s, Stage::Dynamics);
    EXPECT_EQ(contact.getNumContactForces(s), 1);
    return contact.getContactForce(s, 0).getForceOnSurface2()[1].norm();
  };
  for (double depth : {1e-5, 1e-4, 5e-4}) {
    const double ref = forceAt(false, depth);
    ASSERT_GT(ref, 0.0);
    EXPECT_NEAR(forceAt(true, depth), ref, 1e-9 * ref) << depth;
  }
}

}  // namespace
}  // namespace causact
