#include "objects/primitive_contact.h"

#include "objects/contact_mesh.h"
#include "objects/scene_object.h"
#include "objects/smooth_step.h"

#include <algorithm>
#include <cmath>

namespace causact {

using namespace SimTK;

namespace {

constexpr double kRho = kPrimitiveEdgeRadius;

/// Curvature of a fillet of radius ρ at a point whose normal has component `across`
/// (≥ 0) across it (kFilletBlend) [1/m].
double filletCurvature(double across) { return smoothStep5(across / kFilletBlend) / kRho; }

/// From the closest point q on a core shape (the primitive shrunk by ρ) and
/// the sphere centre c outside it: the rounded surface's point, normal and depth.
PrimitiveContactGeometry fromCore(const Vec3& q, const Vec3& c, double r) {
  PrimitiveContactGeometry g;
  const Vec3 d = c - q;
  const double dist = d.norm();
  g.normal = UnitVec3(d / dist, true);
  g.point = q + kRho * Vec3(g.normal);
  g.depth = r - (dist - kRho);
  return g;
}

/// The rounded box's curvatures from the normal alone. With its components' magnitudes
/// sorted a ≥ b ≥ c: on a face b = c = 0, on an edge c = 0 and b is the component across
/// the edge, at a corner both b and c bend the surface; b → 0 is the edge meeting a face,
/// c → 0 the corner meeting an edge.
void setBrickCurvatures(PrimitiveContactGeometry& g) {
  Vec3 m(std::abs(g.normal[0]), std::abs(g.normal[1]), std::abs(g.normal[2]));
  std::sort(&m[0], &m[0] + 3);
  g.curvature1 = filletCurvature(m[1]);
  g.curvature2 = filletCurvature(m[0]);
}

/// The capped cylinder's curvatures from its normal and point:
/// around the axis n_r / (distance of the point from the axis), exact for a surface of
/// revolution (1/R on the side, 0 on the cap); across the rim's fillet, which meets the
/// side where n_z → 0 and the cap where n_r → 0.
void setCylinderCurvatures(PrimitiveContactGeometry& g) {
  const double nr = std::hypot(g.normal[0], g.normal[1]);
  const double nz = std::abs(g.normal[2]);
  const double around = nr > 0 ? nr / std::hypot(g.point[0], g.point[1]) : 0.0;
  const double across = filletCurvature(std::min(nr, nz));
  g.curvature1 = std::max(around, across);
  g.curvature2 = std::min(around, across);
}

}  // namespace

PrimitiveContactGeometry calcSphereBrickContact(const Vec3& h, const Vec3& c, double r) {
  const Vec3 core(std::max(h[0] - kRho, 0.0), std::max(h[1] - kRho, 0.0), std::max(h[2] - kRho, 0.0));
  Vec3 q;
  int clamped = 0;
  for (int i = 0; i < 3; ++i) {
    q[i] = std::clamp(c[i], -core[i], core[i]);
    if (q[i] != c[i]) ++clamped;
  }
  if (clamped > 0) {
    PrimitiveContactGeometry g = fromCore(q, c, r);
    setBrickCurvatures(g);
    return g;
  }
  // centre inside the core box: push out through the nearest face
  int axis = 0;
  double best = Infinity;
  for (int i = 0; i < 3; ++i) {
    const double gap = h[i] - std::abs(c[i]);
    if (gap < best) {
      best = gap;
      axis = i;
    }
  }
  PrimitiveContactGeometry g;
  Vec3 n(0);
  n[axis] = c[axis] >= 0 ? 1 : -1;
  g.normal = UnitVec3(n, true);
  g.point = c;
  g.point[axis] = n[axis] * h[axis];
  g.depth = r + best;
  return g;  // a face: flat
}

PrimitiveContactGeometry calcSphereCylinderContact(double R, const Vec3& c, double r) {
  const double coreR = std::max(R - kRho, 0.0);
  const double topZ = -kRho;  // core's cap
  const double radial = std::hypot(c[0], c[1]);
  const Vec3 radialDir = radial > 0 ? Vec3(c[0] / radial, c[1] / radial, 0) : Vec3(1, 0, 0);
  PrimitiveContactGeometry g;
  if (c[2] > topZ) {
    // above the core's cap: the cap face or the rim
    g = radial <= coreR ? fromCore(Vec3(c[0], c[1], topZ), c, r)
                        : fromCore(coreR * radialDir + Vec3(0, 0, topZ), c, r);
  } else if (radial > coreR) {
    g = fromCore(coreR * radialDir + Vec3(0, 0, c[2]), c, r);  // the side
  } else {
    // centre inside the core: nearest of side and cap
    const double sideGap = R - radial, capGap = -c[2];
    if (sideGap < capGap) {
      g.normal = UnitVec3(radialDir, true);
      g.point = R * radialDir + Vec3(0, 0, c[2]);
      g.depth = r + sideGap;
    } else {
      g.normal = UnitVec3(Vec3(0, 0, 1), true);
      g.point = Vec3(c[0], c[1], 0);
      g.depth = r + capGap;
    }
  }
  setCylinderCurvatures(g);
  return g;
}

double calcEffectiveRadius(const PrimitiveContactGeometry& g, double r) {
  const double R1 = 1.0 / (1.0 / r + g.curvature1);
  const double R2 = 1.0 / (1.0 / r + g.curvature2);
  return std::sqrt(R1 * R2);
}

namespace {

/// Shared tracking logic: `calc` gives the geometry in the primitive frame.
template <class Calc>
bool trackPrimitiveSphere(const Contact& prior, const Transform& X_GP, const Transform& X_GS,
                          const ContactGeometry& sphereGeo, Real cutoff, Contact& current,
                          const Calc& calc, double boundingRadius) {
  const double r = ContactGeometry::Sphere::getAs(sphereGeo).getRadius();
  const Transform X_PS = ~X_GP * X_GS;
  const Vec3& c = X_PS.p();
  // cheap rejection before the exact closest-point computation
  if (c.normSqr() > square(boundingRadius + r + cutoff) && std::isfinite(boundingRadius)) {
    if (prior.getContactId().isValid())
      current = BrokenContact(prior.getSurface1(), prior.getSurface2(), X_PS, cutoff + 1e-6);
    else
      current.clear();
    return true;
  }
  const PrimitiveContactGeometry g = calc(c, r);
  if (g.depth <= -cutoff) {
    if (prior.getContactId().isValid())
      current = BrokenContact(prior.getSurface1(), prior.getSurface2(), X_PS, -g.depth);
    else
      current.clear();
    return true;
  }
  // patch origin halfway between the two undeformed surfaces' contact points
  const Vec3 origin = g.point - 0.5 * g.depth * Vec3(g.normal);
  const double surfaceRadius = g.curvature1 > 0 ? 1.0 / g.curvature1 : Infinity;
  current = CircularPointContact(prior.getSurface1(), surfaceRadius, prior.getSurface2(), r,
                                 X_PS, calcEffectiveRadius(g, r), g.depth, origin, g.normal);
  return true;
}

class BrickSphereTracker : public ContactTracker {
 public:
  BrickSphereTracker()
      : ContactTracker(ContactGeometry::Brick::classTypeId(), ContactGeometry::Sphere::classTypeId()) {}
  bool trackContact(const Contact& prior, const Transform& X_GB, const ContactGeometry& brickGeo,
                    const Transform& X_GS, const ContactGeometry& sphereGeo, Real cutoff,
                    Contact& current) const override {
    const Vec3 h = ContactGeometry::Brick::getAs(brickGeo).getHalfLengths();
    return trackPrimitiveSphere(
        prior, X_GB, X_GS, sphereGeo, cutoff, current,
        [&](const Vec3& c, double r) { return calcSphereBrickContact(h, c, r); }, h.norm());
  }
};

class CylinderSphereTracker : public ContactTracker {
 public:
  CylinderSphereTracker()
      : ContactTracker(ContactGeometry::Cylinder::classTypeId(),
                       ContactGeometry::Sphere::classTypeId()) {}
  bool trackContact(const Contact& prior, const Transform& X_GC, const ContactGeometry& cylGeo,
                    const Transform& X_GS, const ContactGeometry& sphereGeo, Real cutoff,
                    Contact& current) const override {
    const double R = ContactGeometry::Cylinder::getAs(cylGeo).getRadius();
    return trackPrimitiveSphere(
        prior, X_GC, X_GS, sphereGeo, cutoff, current,
        [&](const Vec3& c, double r) { return calcSphereCylinderContact(R, c, r); }, Infinity);
  }
};

}  // namespace

void addBoxContact(Body& body, const Transform& X_BC, const Vec3& h, const ContactMeshParams& mesh,
                   const ObjectContext& ctx) {
  if (ctx.contactModel == ObjectContactModel::ElasticFoundation) {
    addContactMesh(body, X_BC, makeBrickContactMesh(h, mesh.maxEdge), mesh.thickness, ctx,
                   /*smooth=*/false);
    return;
  }
  ContactSurface surface(ContactGeometry::Brick(h), ctx.material);
  if (ctx.worldClique.isValid()) surface.joinClique(ctx.worldClique);
  body.addContactSurface(X_BC, surface);
}

void addCylinderContact(Body& body, const Transform& X_BC, double radius, double halfLength,
                        const ContactMeshParams& mesh, const ObjectContext& ctx) {
  if (ctx.contactModel == ObjectContactModel::ElasticFoundation) {
    addContactMesh(body, X_BC, makeCylinderContactMesh(radius, halfLength, mesh.maxEdge),
                   mesh.thickness, ctx, /*smooth=*/true);
    return;
  }
  // the capped cylinder's frame sits at the centre of its top cap
  ContactSurface surface(ContactGeometry::Cylinder(radius), ctx.material);
  if (ctx.worldClique.isValid()) surface.joinClique(ctx.worldClique);
  body.addContactSurface(X_BC * Transform(Vec3(0, 0, halfLength)), surface);
}

void addPrimitiveContactTrackers(ContactTrackerSubsystem& tracker) {
  tracker.adoptContactTracker(new BrickSphereTracker);
  tracker.adoptContactTracker(new CylinderSphereTracker);
}

}  // namespace causact
