// Analytic Hertz contact between the hand's spheres and the objects' primitives.
//
// Simbody 3.7 tracks Sphere–Brick and Sphere–Cylinder pairs only if a tracker
// is registered for them; these trackers make the objects' bricks and
// cylinders smooth Hertz contact partners (ContactForceGenerator::HertzCircular),
// an alternative to elastic-foundation meshes that is exact for the shapes and
// smooth in the state.
//
// Shape conventions, in the contact surface's frame S:
// - Brick: ContactGeometry::Brick(h), the box |x| ≤ h, edges and corners
//   rounded with radius kPrimitiveEdgeRadius (faces stay at ±h).
// - Cylinder: ContactGeometry::Cylinder(R) is read as a *capped* cylinder: the
//   side r = R for z ≤ 0 and a flat cap at z = 0 (frame origin at the cap's
//   centre), rim rounded with kPrimitiveEdgeRadius. It extends downward without
//   end, so objects place it with its cap on top and its lower part in the table.
#pragma once

#include <Simbody.h>

namespace causact {

/// Radius of the rounded edges and rims of object primitives [m].
constexpr double kPrimitiveEdgeRadius = 0.002;

/// Where a sphere touches a primitive, all in the primitive's frame S.
struct PrimitiveContactGeometry {
  SimTK::Vec3 point;          ///< closest point on the primitive's surface [m]
  SimTK::UnitVec3 normal;     ///< outward surface normal there (toward the sphere)
  double depth = 0;           ///< penetration (> 0) or separation (< 0) [m]
  /// Principal curvatures of the primitive's surface at the point, larger first [1/m]:
  /// 0, 0 on faces and caps; 1/R, 0 on the cylinder's side; up to 1/kPrimitiveEdgeRadius
  /// across edges, rims and corners (see kFilletBlend).
  double curvature1 = 0;
  double curvature2 = 0;
};

/// A fillet's curvature ramps in over the first part of its arc: from 0 where it meets a
/// face (the normal's component across the fillet, sin of the arc angle, is 0) to 1/ρ
/// where that component reaches kFilletBlend (30°), smoothly (quintic step): a Hertz patch
/// near the tangent line bears on face and fillet at once, and the force stays smooth as a
/// sphere slides onto an edge (choice measured: docs/experiments.md, "fillet curvature blend").
constexpr double kFilletBlend = 0.5;

/// Sphere (centre c_S, radius r) against the rounded box of half-lengths h.
PrimitiveContactGeometry calcSphereBrickContact(const SimTK::Vec3& h, const SimTK::Vec3& c_S,
                                                double r);
/// Sphere (centre c_S, radius r) against the capped cylinder of radius R.
PrimitiveContactGeometry calcSphereCylinderContact(double R, const SimTK::Vec3& c_S, double r);

/// Effective Hertz radius of a sphere of radius r on the surface at g [m]: the geometric
/// mean of the principal relative radii 1/(1/r + κ1) and 1/(1/r + κ2) (exact for a sphere
/// on a plane or on a sphere; within a few per cent for the load–approach law of a sphere
/// on a cylinder at these ratios).
double calcEffectiveRadius(const PrimitiveContactGeometry& g, double r);

struct ObjectContext;
struct ContactMeshParams;

/// Adds the contact surface of a box (centre and axes X_BC in body B,
/// half-lengths h [m]) in the context's contact model.
void addBoxContact(SimTK::Body& body, const SimTK::Transform& X_BC, const SimTK::Vec3& h,
                   const ContactMeshParams& mesh, const ObjectContext& ctx);
/// Adds the contact surface of a vertical cylinder (centre and axes X_BC in B,
/// axis along C's z, radius and half-length [m]) in the context's contact model.
void addCylinderContact(SimTK::Body& body, const SimTK::Transform& X_BC, double radius,
                        double halfLength, const ContactMeshParams& mesh, const ObjectContext& ctx);

/// Registers the Brick–Sphere and Cylinder–Sphere trackers (call before
/// realizeTopology()).
void addPrimitiveContactTrackers(SimTK::ContactTrackerSubsystem& tracker);

}  // namespace causact
