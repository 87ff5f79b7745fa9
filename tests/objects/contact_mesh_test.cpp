// The contact meshes are closed, outward-facing, as fine as asked, and enclose
// the solid they stand for (areas and volumes against the analytic solids).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "objects/contact_mesh.h"

namespace causact {
namespace {

struct MeshStats {
  int vertices = 0, edges = 0, faces = 0;
  double area = 0, volume = 0;
  double longestEdge = 0;  ///< over all triangle edges (quad diagonals included) [m]
  double longestSide = 0;  ///< over each triangle's second-longest edge (quad sides) [m]
  bool outward = true;     ///< every face normal points away from the (interior) origin
};

MeshStats calcStats(const SimTK::PolygonalMesh& mesh) {
  const SimTK::ContactGeometry::TriangleMesh tri(mesh);  // throws unless closed manifold
  MeshStats s;
  s.vertices = tri.getNumVertices();
  s.edges = tri.getNumEdges();
  s.faces = tri.getNumFaces();
  for (int f = 0; f < s.faces; ++f) {
    const SimTK::Vec3 a = tri.getVertexPosition(tri.getFaceVertex(f, 0));
    const SimTK::Vec3 b = tri.getVertexPosition(tri.getFaceVertex(f, 1));
    const SimTK::Vec3 c = tri.getVertexPosition(tri.getFaceVertex(f, 2));
    s.area += tri.getFaceArea(f);
    s.volume += SimTK::dot(a, SimTK::cross(b, c)) / 6;  // divergence theorem
    if (SimTK::dot(tri.getFaceNormal(f), (a + b + c) / 3) <= 0) s.outward = false;
    double e[3] = {(a - b).norm(), (b - c).norm(), (c - a).norm()};
    std::sort(e, e + 3);
    s.longestEdge = std::max(s.longestEdge, e[2]);
    s.longestSide = std::max(s.longestSide, e[1]);
  }
  return s;
}

TEST(ContactMeshTest, BrickIsClosedOutwardAndFine) {
  const double maxEdge = 0.005;
  for (const SimTK::Vec3& half : {SimTK::Vec3(0.06, 0.06, 0.005), SimTK::Vec3(0.01, 0.01, 0.08),
                                 SimTK::Vec3(0.005, 0.06, 0.07), SimTK::Vec3(0.0012, 0.02, 0.003)}) {
    const MeshStats s = calcStats(makeBrickContactMesh(half, maxEdge));
    EXPECT_EQ(s.vertices - s.edges + s.faces, 2) << half;  // Euler: a sphere-like surface
    EXPECT_TRUE(s.outward) << half;
    EXPECT_LE(s.longestSide, maxEdge + 1e-12) << half;
    EXPECT_LE(s.longestEdge, std::sqrt(2.0) * maxEdge + 1e-12) << half;
    const double area = 8 * (half[0] * half[1] + half[1] * half[2] + half[2] * half[0]);
    EXPECT_NEAR(s.area, area, 1e-12) << half;
    EXPECT_NEAR(s.volume, 8 * half[0] * half[1] * half[2], 1e-12) << half;
  }
}

TEST(ContactMeshTest, CylinderIsClosedOutwardAndFine) {
  const double maxEdge = 0.005, r = 0.03, h = 0.07;
  const MeshStats s = calcStats(makeCylinderContactMesh(r, h, maxEdge));
  EXPECT_EQ(s.vertices - s.edges + s.faces, 2);
  EXPECT_TRUE(s.outward);
  EXPECT_LE(s.longestSide, maxEdge + 1e-12);
  EXPECT_LE(s.longestEdge, std::sqrt(2.0) * maxEdge + 1e-12);
  // an inscribed polygonal prism: slightly less than the true solid
  const double area = 2 * M_PI * r * 2 * h + 2 * M_PI * r * r;
  const double volume = M_PI * r * r * 2 * h;
  EXPECT_LT(s.area, area);
  EXPECT_NEAR(s.area, area, 0.005 * area);
  EXPECT_LT(s.volume, volume);
  EXPECT_NEAR(s.volume, volume, 0.005 * volume);
  // far fewer triangles than PolygonalMesh::createCylinderMesh at this resolution (~8000)
  EXPECT_LT(s.faces, 3500);
  std::printf("cylinder contact mesh: %d triangles, longest edge %.2f mm\n", s.faces,
              1000 * s.longestEdge);
}

TEST(ContactMeshTest, RejectsNonPositiveSizes) {
  EXPECT_THROW(makeBrickContactMesh(SimTK::Vec3(0.01, 0, 0.01), 0.005), std::invalid_argument);
  EXPECT_THROW(makeCylinderContactMesh(0.01, 0.01, 0), std::invalid_argument);
}

}  // namespace
}  // namespace causact
