#include "objects/contact_mesh.h"

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

namespace causact {
namespace {

int segmentsFor(double length, double maxEdge) {
  return std::max(1, static_cast<int>(std::ceil(length / maxEdge - 1e-9)));
}

void addQuad(SimTK::PolygonalMesh& mesh, int a, int b, int c, int d) {
  SimTK::Array_<int> face;
  face.push_back(a);
  face.push_back(b);
  face.push_back(c);
  face.push_back(d);
  mesh.addFace(face);
}

void addTriangle(SimTK::PolygonalMesh& mesh, int a, int b, int c) {
  SimTK::Array_<int> face;
  face.push_back(a);
  face.push_back(b);
  face.push_back(c);
  mesh.addFace(face);
}

}  // namespace

SimTK::PolygonalMesh makeBrickContactMesh(const SimTK::Vec3& halfDims, double maxEdge) {
  if (maxEdge <= 0 || halfDims[0] <= 0 || halfDims[1] <= 0 || halfDims[2] <= 0)
    throw std::invalid_argument("makeBrickContactMesh: non-positive size");
  const std::array<int, 3> n = {segmentsFor(2 * halfDims[0], maxEdge),
                                segmentsFor(2 * halfDims[1], maxEdge),
                                segmentsFor(2 * halfDims[2], maxEdge)};
  SimTK::PolygonalMesh mesh;
  // vertices live on an integer lattice (i, j, k), shared between faces
  std::map<std::array<int, 3>, int> vertexOf;
  auto vertex = [&](const std::array<int, 3>& ijk) {
    auto it = vertexOf.find(ijk);
    if (it != vertexOf.end()) return it->second;
    SimTK::Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = -halfDims[a] + 2 * halfDims[a] * ijk[a] / n[a];
    const int v = mesh.addVertex(p);
    vertexOf.emplace(ijk, v);
    return v;
  };
  // each face: normal axis k at side s, in-plane axes (u, v) with u × v = outward normal
  for (int k = 0; k < 3; ++k) {
    for (int side = 0; side < 2; ++side) {
      int u = (k + 1) % 3, v = (k + 2) % 3;  // u × v = +k
      if (side == 0) std::swap(u, v);        // -k face
      for (int i = 0; i < n[u]; ++i) {
        for (int j = 0; j < n[v]; ++j) {
          auto corner = [&](int di, int dj) {
            std::array<int, 3> ijk{};
            ijk[k] = side == 0 ? 0 : n[k];
            ijk[u] = i + di;
            ijk[v] = j + dj;
            return vertex(ijk);
          };
          addQuad(mesh, corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1));
        }
      }
    }
  }
  return mesh;
}

SimTK::PolygonalMesh makeCylinderContactMesh(double radius, double halfLength,
                                             double maxEdge) {
  if (maxEdge <= 0 || radius <= 0 || halfLength <= 0)
    throw std::invalid_argument("makeCylinderContactMesh: non-positive size");
  const int nSides = std::max(12, segmentsFor(2 * SimTK::Pi * radius, maxEdge));
  const int nRings = segmentsFor(2 * halfLength, maxEdge);
  const int nCap = segmentsFor(radius, maxEdge);
  SimTK::PolygonalMesh mesh;
  auto ringPoint = [&](double r, int j, double z) {
    const double phi = 2 * SimTK::Pi * j / nSides;
    return SimTK::Vec3(r * std::cos(phi), r * std::sin(phi), z);
  };
  // side: ring k at z_k, vertex j at angle φ_j; quads ordered (φ, z): φ̂ × ẑ = radial
  std::vector<std::vector<int>> side(nRings + 1, std::vector<int>(nSides));
  for (int k = 0; k <= nRings; ++k) {
    const double z = -halfLength + 2 * halfLength * k / nRings;
    for (int j = 0; j < nSides; ++j) side[k][j] = mesh.addVertex(ringPoint(radius, j, z));
  }
  for (int k = 0; k < nRings; ++k)
    for (int j = 0; j < nSides; ++j) {
      const int jn = (j + 1) % nSides;
      addQuad(mesh, side[k][j], side[k][jn], side[k + 1][jn], side[k + 1][j]);
    }
  // caps: concentric rings, outermost shared with the side, fan at the centre
  for (int top = 0; top < 2; ++top) {
    const double z = top ? halfLength : -halfLength;
    std::vector<std::vector<int>> ring(nCap + 1);
    ring[nCap] = side[top ? nRings : 0];
    for (int m = 1; m < nCap; ++m) {
      ring[m].resize(nSides);
      for (int j = 0; j < nSides; ++j)
        ring[m][j] = mesh.addVertex(ringPoint(radius * m / nCap, j, z));
    }
    const int centre = mesh.addVertex(SimTK::Vec3(0, 0, z));
    for (int j = 0; j < nSides; ++j) {
      const int jn = (j + 1) % nSides;
      // radial × tangential = +z: keep that order on the top cap, reverse it below
      if (top) {
        addTriangle(mesh, centre, ring[1][j], ring[1][jn]);
      } else {
        addTriangle(mesh, centre, ring[1][jn], ring[1][j]);
      }
      for (int m = 1; m < nCap; ++m) {
        if (top)
          addQuad(mesh, ring[m][j], ring[m + 1][j], ring[m + 1][jn], ring[m][jn]);
        else
          addQuad(mesh, ring[m][j], ring[m][jn], ring[m + 1][jn], ring[m + 1][j]);
      }
    }
  }
  return mesh;
}

void addContactMesh(SimTK::Body& body, const SimTK::Transform& X_BS,
                    const SimTK::PolygonalMesh& mesh, double thickness,
                    const ObjectContext& ctx, bool smooth) {
  if (thickness <= 0) throw std::invalid_argument("addContactMesh: thickness must be > 0");
  SimTK::ContactSurface surface(SimTK::ContactGeometry::TriangleMesh(mesh, smooth),
                                ctx.material, thickness);
  if (ctx.worldClique.isValid()) surface.joinClique(ctx.worldClique);
  body.addContactSurface(X_BS, surface);
}

}  // namespace causact
