// Fine, closed triangle meshes for the objects' contact surfaces.
//
// Simbody tracks Sphere–TriangleMesh pairs but, without the trackers of
// primitive_contact.h, silently ignores Sphere–Brick and anything with
// ContactGeometry::Cylinder (docs/platform.md), so under the elastic-foundation
// contact model every surface the hand may touch is a ContactGeometry::TriangleMesh.
// Its elastic-foundation springs sit at triangle centroids: against taxel spheres of
// radius 5–8 mm the grid spacing must be ≲ 5 mm. PolygonalMesh::createBrickMesh and
// createCylinderMesh refine every face together (a 5 mm cylinder needs ~8000
// triangles, half of them in the caps), so these builders lay a uniform grid of quads
// whose sides are at most `maxEdge` on each face instead (TriangleMesh splits each
// quad into two triangles, so the longest triangle edge is the quad diagonal
// ≤ √2·maxEdge).
#pragma once

#include <Simbody.h>

#include "objects/scene_object.h"

namespace causact {

/// Resolution and elastic layer of an object's contact meshes.
struct ContactMeshParams {
  /// Largest quad side of the contact grid [m]. At 5 mm a 6 mm sphere pressed
  /// with 2 N (E = 1e6 Pa) meets 4–5 elastic-foundation springs
  /// (tests/objects/cylinder_test.cpp); the cylinder mesh has 2964 triangles.
  double maxEdge = 0.005;
  /// Elastic-foundation layer thickness h of object surfaces [m]: the layer's
  /// pressure is ≈ E·δ/h for penetration δ and material stiffness E.
  double thickness = 0.005;
};

/// Closed brick mesh centred at the mesh frame origin, faces axis-aligned, with
/// half dimensions `halfDims` [m] and quad sides ≤ maxEdge [m] on every face.
SimTK::PolygonalMesh makeBrickContactMesh(const SimTK::Vec3& halfDims, double maxEdge);

/// Closed cylinder mesh with its axis along the mesh frame's z, centred at its
/// origin, radius `radius` [m], half length `halfLength` [m]. The side is a grid
/// of n = ⌈2πr/maxEdge⌉ facets by ⌈2·halfLength/maxEdge⌉ rings; each cap is
/// ⌈r/maxEdge⌉ concentric rings of n quads around a triangle fan.
SimTK::PolygonalMesh makeCylinderContactMesh(double radius, double halfLength,
                                             double maxEdge);

/// Adds `mesh` as a contact surface on `body` at pose X_BS, with ctx.material,
/// thickness `thickness` [m] and joined to ctx.worldClique (if valid).
void addContactMesh(SimTK::Body& body, const SimTK::Transform& X_BS,
                    const SimTK::PolygonalMesh& mesh, double thickness,
                    const ObjectContext& ctx, bool smooth);

}  // namespace causact
