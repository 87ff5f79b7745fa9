// Tessellator: surfaces against their analytic shapes, normals, closed and outward-wound
// meshes, inscribed-polyhedron areas and volumes, poses, scale factors and appearance.
#include "biomech/retina/tessellator.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace causact {
namespace {

using SimTK::Pi;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::UnitVec3;
using SimTK::Vec3;

Vec3 position(const TessVertex& v) { return Vec3(v.p[0], v.p[1], v.p[2]); }
Vec3 normal(const TessVertex& v) { return Vec3(v.n[0], v.n[1], v.n[2]); }

// a pose with a rotation about an oblique axis and an offset, so no axis stays put
const Transform X_GB_oblique(Rotation(0.7, UnitVec3(1, 2, 3)), Vec3(0.3, -0.1, 0.2));

std::vector<TessItem> tessellate(const SimTK::DecorativeGeometry& g,
                                 const Transform& X_GB = Transform(),
                                 const TessellationOptions& options = {}) {
  std::vector<TessItem> out;
  appendTessellation(g, X_GB, 7, options, out);
  return out;
}

// the one item a decoration must give
TessItem tessellateOne(const SimTK::DecorativeGeometry& g, const Transform& X_GB = Transform(),
                       const TessellationOptions& options = {}) {
  std::vector<TessItem> items = tessellate(g, X_GB, options);
  if (items.size() != 1) {
    throw std::runtime_error("expected one item, got " + std::to_string(items.size()));
  }
  return std::move(items[0]);
}

// area, signed volume (divergence theorem: V = sum p0 . (p1 x p2) / 6) of a triangle list
struct Measures {
  double area = 0;
  double volume = 0;
};
Measures measure(const TessItem& it) {
  Measures m;
  for (std::size_t t = 0; t + 2 < it.v.size(); t += 3) {
    const Vec3 p0 = position(it.v[t]);
    const Vec3 p1 = position(it.v[t + 1]);
    const Vec3 p2 = position(it.v[t + 2]);
    m.area += 0.5 * SimTK::cross(p1 - p0, p2 - p0).norm();
    m.volume += SimTK::dot(p0, SimTK::cross(p1, p2)) / 6.0;
  }
  return m;
}

// Topology of a triangle list after welding vertices closer than 1e-6 m (seams and poles are
// computed twice). closedAndOriented: every directed edge occurs once and its reverse once,
// i.e. each edge is shared by exactly two triangles that traverse it in opposite directions.
struct Topology {
  int vertices = 0;
  int edges = 0;
  int faces = 0;
  int degenerate = 0;  // triangles with two welded corners
  bool closedAndOriented = true;
  int euler() const { return vertices - edges + faces; }
};
Topology calcTopology(const TessItem& it) {
  const double cell = 1e-5;
  const double tol = 1e-6;
  std::vector<Vec3> unique;
  std::map<std::array<long, 3>, std::vector<int>> grid;
  auto weld = [&](const Vec3& p) {
    std::array<long, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = long(std::floor(p[k] / cell));
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto found = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (found == grid.end()) continue;
          for (int i : found->second)
            if ((unique[i] - p).norm() < tol) return i;
        }
    unique.push_back(p);
    grid[c].push_back(int(unique.size()) - 1);
    return int(unique.size()) - 1;
  };
  Topology topo;
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t t = 0; t + 2 < it.v.size(); t += 3) {
    const int a = weld(position(it.v[t]));
    const int b = weld(position(it.v[t + 1]));
    const int c = weld(position(it.v[t + 2]));
    ++topo.faces;
    if (a == b || b == c || c == a) {
      ++topo.degenerate;
      continue;
    }
    ++directed[{a, b}];
    ++directed[{b, c}];
    ++directed[{c, a}];
  }
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) {
      topo.closedAndOriented = false;
    }
  }
  topo.vertices = int(unique.size());
  topo.edges = int(directed.size() / 2);
  return topo;
}

// area and volume of a regular k-gon inscribed in a circle of radius r
double inscribedPolygonArea(int k, double r) { return 0.5 * k * r * r * std::sin(2 * Pi / k); }
double inscribedPolygonPerimeter(int k, double r) { return 2 * k * r * std::sin(Pi / k); }

TEST(Tessellator, SphereVerticesLieOnTheSphereWithRadialUnitNormals) {
  const double r = 0.05;
  SimTK::DecorativeSphere g(r);
  const Vec3 centre_B(0.01, 0.02, -0.03);
  g.setTransform(Transform(centre_B));
  const TessItem it = tessellateOne(g, X_GB_oblique);
  const Vec3 centre_G = X_GB_oblique * centre_B;
  ASSERT_GT(it.v.size(), 1000u);
  for (const TessVertex& v : it.v) {
    const Vec3 radial = position(v) - centre_G;
    EXPECT_NEAR(radial.norm(), r, 2e-7);
    EXPECT_NEAR(normal(v).norm(), 1.0, 1e-6);
    EXPECT_GT(SimTK::dot(normal(v), radial / radial.norm()), 1 - 1e-6);
  }
}

// vertices on x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 (local frame D), normals along its gradient
void expectOnEllipsoid(const TessItem& it, const Transform& X_GD, const Vec3& radii) {
  ASSERT_GT(it.v.size(), 1000u);
  for (const TessVertex& v : it.v) {
    const Vec3 p_D = ~X_GD * position(v);
    double f = 0;
    Vec3 grad_D;
    for (int k = 0; k < 3; ++k) {
      f += p_D[k] * p_D[k] / (radii[k] * radii[k]);
      grad_D[k] = 2 * p_D[k] / (radii[k] * radii[k]);
    }
    EXPECT_NEAR(f, 1.0, 2e-5);
    const Vec3 n_G = X_GD.R() * grad_D.normalize();
    EXPECT_NEAR(normal(v).norm(), 1.0, 1e-6);
    EXPECT_GT(SimTK::dot(normal(v), n_G), 1 - 1e-5);
  }
}

TEST(Tessellator, EllipsoidVerticesLieOnTheSurfaceWithGradientNormals) {
  const Vec3 radii(0.03, 0.05, 0.08);
  SimTK::DecorativeEllipsoid g(radii);
  const Transform X_BD(Rotation(-0.4, UnitVec3(0, 1, 1)), Vec3(0.0, 0.01, 0.02));
  g.setTransform(X_BD);
  expectOnEllipsoid(tessellateOne(g, X_GB_oblique), X_GB_oblique * X_BD, radii);
}

TEST(Tessellator, ScaleFactorsStretchASphereIntoAnEllipsoid) {
  SimTK::DecorativeSphere g(0.04);
  g.setScaleFactors(Vec3(1.0, 2.0, 0.5));
  expectOnEllipsoid(tessellateOne(g, X_GB_oblique), X_GB_oblique, Vec3(0.04, 0.08, 0.02));
}

TEST(Tessellator, ClosedSurfacesAreWatertightAndWoundOutward) {
  SimTK::DecorativeSphere scaledSphere(0.04);
  scaledSphere.setScaleFactors(Vec3(1.0, 2.0, 0.5));
  struct Case {
    std::string name;
    TessItem item;
    int euler;
  };
  const std::vector<Case> cases = {
      {"sphere", tessellateOne(SimTK::DecorativeSphere(0.05), X_GB_oblique), 2},
      {"ellipsoid",
       tessellateOne(SimTK::DecorativeEllipsoid(Vec3(0.03, 0.05, 0.08)), X_GB_oblique), 2},
      {"scaled sphere", tessellateOne(scaledSphere, X_GB_oblique), 2},
      {"brick", tessellateOne(SimTK::DecorativeBrick(Vec3(0.02, 0.03, 0.05)), X_GB_oblique), 2},
      {"cylinder", tessellateOne(SimTK::DecorativeCylinder(0.03, 0.06), X_GB_oblique), 2},
      {"cone",
       tessellateOne(SimTK::DecorativeCone(Vec3(0.01, 0, 0), UnitVec3(1, 1, 0), 0.08, 0.03),
                     X_GB_oblique),
       2},
      {"torus", tessellateOne(SimTK::DecorativeTorus(0.06, 0.015), X_GB_oblique), 0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Topology topo = calcTopology(c.item);
    EXPECT_EQ(topo.degenerate, 0);
    EXPECT_TRUE(topo.closedAndOriented);
    EXPECT_EQ(topo.euler(), c.euler);
    EXPECT_GT(measure(c.item).volume, 0.0);  // outward: positive signed volume
  }
}

// relative error of the inscribed sphere's area and volume at a tessellation multiplier
std::pair<double, double> sphereErrors(double tessellation) {
  const double r = 0.05;
  TessellationOptions options;
  options.tessellation = tessellation;
  const Measures m = measure(tessellateOne(SimTK::DecorativeSphere(r), X_GB_oblique, options));
  return {1 - m.area / (4 * Pi * r * r), 1 - m.volume / (4.0 / 3.0 * Pi * r * r * r)};
}

TEST(Tessellator, SphereAreaAndVolumeConvergeAtSecondOrder) {
  const auto [area1, volume1] = sphereErrors(1);
  const auto [area2, volume2] = sphereErrors(2);
  const auto [area4, volume4] = sphereErrors(4);
  // an inscribed convex polyhedron has less area and volume than the sphere
  for (double e : {area1, area2, area4, volume1, volume2, volume4}) EXPECT_GT(e, 0.0);
  // twice the segments in each direction: a quarter of the error
  EXPECT_NEAR(area1 / area2, 4.0, 0.3);
  EXPECT_NEAR(area2 / area4, 4.0, 0.3);
  EXPECT_NEAR(volume1 / volume2, 4.0, 0.3);
  EXPECT_NEAR(volume2 / volume4, 4.0, 0.3);
  EXPECT_LT(area4, 5e-4);
  EXPECT_LT(volume4, 1e-3);
}

TEST(Tessellator, ProlateSpheroidAreaApproachesTheAnalyticArea) {
  const double a = 0.03;
  const double c = 0.07;
  const double e = std::sqrt(1 - a * a / (c * c));
  const double area = 2 * Pi * a * a * (1 + c / (a * e) * std::asin(e));
  const double volume = 4.0 / 3.0 * Pi * a * a * c;
  double previous = 1;
  for (double tessellation : {1.0, 2.0, 4.0}) {
    TessellationOptions options;
    options.tessellation = tessellation;
    const Measures m =
        measure(tessellateOne(SimTK::DecorativeEllipsoid(Vec3(a, a, c)), Transform(), options));
    const double err = 1 - m.area / area;
    EXPECT_GT(err, 0.0);
    EXPECT_LT(err, previous / 3);
    EXPECT_GT(1 - m.volume / volume, 0.0);
    previous = err;
  }
  EXPECT_LT(previous, 3e-4);
}

// bounding box of an item's vertices in frame D
std::pair<Vec3, Vec3> boundingBox(const TessItem& it, const Transform& X_GD) {
  Vec3 lo(1e30);
  Vec3 hi(-1e30);
  for (const TessVertex& v : it.v) {
    const Vec3 p = ~X_GD * position(v);
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  return {lo, hi};
}

TEST(Tessellator, BrickHasItsBoxVolumeAreaAndFlatFaceNormals) {
  const Vec3 h(0.02, 0.03, 0.05);
  const TessItem it = tessellateOne(SimTK::DecorativeBrick(h), X_GB_oblique);
  ASSERT_EQ(it.v.size(), 36u);  // 6 faces x 2 triangles
  const auto [lo, hi] = boundingBox(it, X_GB_oblique);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(lo[k], -h[k], 1e-7);
    EXPECT_NEAR(hi[k], h[k], 1e-7);
  }
  const Measures m = measure(it);
  EXPECT_NEAR(m.volume / (8 * h[0] * h[1] * h[2]), 1.0, 1e-5);
  EXPECT_NEAR(m.area / (8 * (h[0] * h[1] + h[1] * h[2] + h[2] * h[0])), 1.0, 1e-5);
  for (std::size_t t = 0; t < it.v.size(); t += 3) {
    const Vec3 g = SimTK::cross(position(it.v[t + 1]) - position(it.v[t]),
                                position(it.v[t + 2]) - position(it.v[t]));
    for (int k = 0; k < 3; ++k) EXPECT_GT(SimTK::dot(normal(it.v[t + k]), g / g.norm()), 1 - 1e-5);
  }
}

TEST(Tessellator, CylinderIsTheInscribedPrism) {
  const double r = 0.03;
  const double halfHeight = 0.06;
  for (double resolution : {1.0, 2.0}) {
    SCOPED_TRACE(resolution);
    const int k = int(48 * resolution);
    SimTK::DecorativeCylinder g(r, halfHeight);
    g.setResolution(resolution);
    const TessItem it = tessellateOne(g, X_GB_oblique);
    ASSERT_EQ(it.v.size(), std::size_t(3 * 4 * k));  // side 2k, caps k each
    const auto [lo, hi] = boundingBox(it, X_GB_oblique);
    EXPECT_NEAR(lo[1], -halfHeight, 1e-7);  // axis = local y
    EXPECT_NEAR(hi[1], halfHeight, 1e-7);
    for (int axis : {0, 2}) {
      EXPECT_NEAR(lo[axis], -r, 1e-7);
      EXPECT_NEAR(hi[axis], r, 1e-7);
    }
    const Measures m = measure(it);
    EXPECT_NEAR(m.volume / (inscribedPolygonArea(k, r) * 2 * halfHeight), 1.0, 1e-5);
    EXPECT_NEAR(m.area / (2 * inscribedPolygonArea(k, r) +
                          inscribedPolygonPerimeter(k, r) * 2 * halfHeight),
                1.0, 1e-5);
  }
}

TEST(Tessellator, ConeIsTheInscribedPyramid) {
  const Vec3 base(0.01, 0.0, 0.02);
  const UnitVec3 d(1, 1, 0);
  const double height = 0.08;
  const double r = 0.03;
  const TessItem it = tessellateOne(SimTK::DecorativeCone(base, d, height, r), X_GB_oblique);
  const int k = 48;
  ASSERT_EQ(it.v.size(), std::size_t(3 * 2 * k));  // side k, base k
  double maxAlong = -1;
  for (const TessVertex& v : it.v) {
    const Vec3 p = ~X_GB_oblique * position(v) - base;
    const double along = SimTK::dot(p, d);
    maxAlong = std::max(maxAlong, along);
    // on the lateral surface (distance from the axis = r (1 - along / height)) or the base
    const double fromAxis = (p - along * d).norm();
    if (std::abs(along) > 1e-7) {
      EXPECT_NEAR(fromAxis, r * (1 - along / height), 1e-6);
    }
    else EXPECT_LE(fromAxis, r + 1e-7);
  }
  EXPECT_NEAR(maxAlong, height, 1e-7);
  EXPECT_NEAR(measure(it).volume / (inscribedPolygonArea(k, r) * height / 3), 1.0, 1e-5);
}

TEST(Tessellator, CircleIsTheInscribedPolygonFacingLocalZ) {
  const double r = 0.04;
  const TessItem it = tessellateOne(SimTK::DecorativeCircle(r), X_GB_oblique);
  const int k = 48;
  ASSERT_EQ(it.v.size(), std::size_t(3 * k));
  const Vec3 z_G = X_GB_oblique.R() * Vec3(0, 0, 1);
  for (const TessVertex& v : it.v) {
    EXPECT_NEAR((~X_GB_oblique * position(v))[2], 0.0, 1e-7);
    EXPECT_GT(SimTK::dot(normal(v), z_G), 1 - 1e-6);
  }
  EXPECT_NEAR(measure(it).area / inscribedPolygonArea(k, r), 1.0, 1e-5);
}

TEST(Tessellator, TorusVolumeApproachesPappus) {
  const double big = 0.06;
  const double small = 0.015;
  const TessItem it = tessellateOne(SimTK::DecorativeTorus(big, small), X_GB_oblique);
  EXPECT_EQ(it.v.size(), std::size_t(3 * 2 * 48 * 20));
  const double volume = 2 * Pi * Pi * big * small * small;  // Pappus
  const double area = 4 * Pi * Pi * big * small;
  EXPECT_NEAR(measure(it).volume / volume, 1.0, 0.02);
  EXPECT_NEAR(measure(it).area / area, 1.0, 0.02);
}

TEST(Tessellator, PolygonMeshKeepsItsFacesAndWinding) {
  const Vec3 h(0.02, 0.03, 0.04);
  const SimTK::PolygonalMesh mesh = SimTK::PolygonalMesh::createBrickMesh(h, 2);
  int triangles = 0;
  for (int f = 0; f < mesh.getNumFaces(); ++f) triangles += mesh.getNumVerticesForFace(f) - 2;
  const TessItem it = tessellateOne(SimTK::DecorativeMesh(mesh), X_GB_oblique);
  EXPECT_EQ(it.v.size(), std::size_t(3 * triangles));
  EXPECT_NEAR(measure(it).volume / (8 * h[0] * h[1] * h[2]), 1.0, 1e-5);
  const Topology topo = calcTopology(it);
  EXPECT_TRUE(topo.closedAndOriented);
  EXPECT_EQ(topo.euler(), 2);
  for (const TessVertex& v : it.v) EXPECT_NEAR(normal(v).norm(), 1.0, 1e-6);
}

TEST(Tessellator, AppearanceAndBodyFollowTheDecoration) {
  TessellationOptions options;
  options.defaultColor = Vec3(0.1, 0.2, 0.3);
  const TessItem plain = tessellateOne(SimTK::DecorativeBrick(Vec3(0.01)), Transform(), options);
  EXPECT_EQ(plain.prim, Primitive::Triangles);
  EXPECT_EQ(plain.bodyId, 7);
  EXPECT_FLOAT_EQ(plain.rgba[0], 0.1f);
  EXPECT_FLOAT_EQ(plain.rgba[1], 0.2f);
  EXPECT_FLOAT_EQ(plain.rgba[2], 0.3f);
  EXPECT_FLOAT_EQ(plain.rgba[3], 1.0f);

  SimTK::DecorativeBrick glass(Vec3(0.01));
  glass.setColor(Vec3(0.9, 0.5, 0.0)).setOpacity(0.4);
  const TessItem tinted = tessellateOne(glass, Transform(), options);
  EXPECT_FLOAT_EQ(tinted.rgba[0], 0.9f);
  EXPECT_FLOAT_EQ(tinted.rgba[1], 0.5f);
  EXPECT_FLOAT_EQ(tinted.rgba[2], 0.0f);
  EXPECT_FLOAT_EQ(tinted.rgba[3], 0.4f);

  EXPECT_TRUE(tessellate(SimTK::DecorativeText("label")).empty());

  SimTK::DecorativeBrick wire(Vec3(0.01));
  wire.setRepresentation(SimTK::DecorativeGeometry::DrawWireframe);
  const TessItem edges = tessellateOne(wire);
  EXPECT_EQ(edges.prim, Primitive::Lines);
  EXPECT_EQ(edges.v.size(), 12u * 6u);  // 3 edges of 2 vertices per triangle
}

TEST(Tessellator, LinesPointsAndFramesAreOptional) {
  const SimTK::DecorativeLine line(Vec3(0, 0, 0), Vec3(0.1, 0, 0));
  const TessItem seg = tessellateOne(line, X_GB_oblique);
  EXPECT_EQ(seg.prim, Primitive::Lines);
  ASSERT_EQ(seg.v.size(), 2u);
  EXPECT_NEAR((position(seg.v[0]) - X_GB_oblique.p()).norm(), 0.0, 1e-7);
  EXPECT_NEAR((position(seg.v[1]) - X_GB_oblique * Vec3(0.1, 0, 0)).norm(), 0.0, 1e-7);
  EXPECT_EQ(tessellateOne(SimTK::DecorativePoint(Vec3(0))).prim, Primitive::Points);

  TessellationOptions options;
  options.drawLines = false;
  EXPECT_TRUE(tessellate(line, Transform(), options).empty());
  EXPECT_TRUE(tessellate(SimTK::DecorativePoint(Vec3(0)), Transform(), options).empty());

  EXPECT_TRUE(tessellate(SimTK::DecorativeFrame(0.1)).empty());  // frames off by default
  options.drawFrames = true;
  const std::vector<TessItem> axes = tessellate(SimTK::DecorativeFrame(0.1), X_GB_oblique, options);
  ASSERT_EQ(axes.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    const Vec3 tip = ~X_GB_oblique * position(axes[k].v[1]);
    EXPECT_NEAR((tip - 0.1 * Vec3(k == 0, k == 1, k == 2)).norm(), 0.0, 1e-7);
    EXPECT_GT(axes[k].rgba[k], axes[k].rgba[(k + 1) % 3]);  // axis k in colour channel k
  }
}

TEST(Tessellator, SystemDecorationsArePosedByTheirBodies) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  const double r = 0.02;
  SimTK::Body::Rigid body(SimTK::MassProperties(1, Vec3(0), SimTK::UnitInertia(1)));
  body.addDecoration(Transform(), SimTK::DecorativeSphere(r));
  SimTK::MobilizedBody::Translation mob(matter.Ground(), Transform(), body, Transform());
  SimTK::State state = system.realizeTopology();
  const Vec3 p_W(0.3, -0.2, 0.1);
  mob.setQToFitTranslation(state, p_W);  // not realized: tessellateSystem realizes a copy

  const std::vector<TessItem> items = tessellateSystem(system, state, {});
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0].bodyId, int(mob.getMobilizedBodyIndex()));
  for (const TessVertex& v : items[0].v) EXPECT_NEAR((position(v) - p_W).norm(), r, 2e-7);
}

}  // namespace
}  // namespace causact
