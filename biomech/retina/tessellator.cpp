#include "biomech/retina/tessellator.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <utility>

namespace causact {
namespace {

using SimTK::Transform;
using SimTK::Vec3;

TessVertex makeVertex(const Vec3& p, const Vec3& n) {
  return TessVertex{{float(p[0]), float(p[1]), float(p[2])},
                    {float(n[0]), float(n[1]), float(n[2])}};
}

Vec3 toVec3(const float* a) { return Vec3(a[0], a[1], a[2]); }

// a unit vector perpendicular to unit d, and a second completing a right-handed frame
void calcPerpendiculars(const Vec3& d, Vec3& u, Vec3& w) {
  const Vec3 helper = std::abs(d[0]) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  u = SimTK::cross(d, helper);
  u /= u.norm();
  w = SimTK::cross(d, u);
}

// Visitor that turns each DecorativeGeometry into world-space primitives (the same interface
// Simbody's own visualizer implements). Local shapes are built in the decoration's frame D,
// scaled by its scale factors, then posed by X_GD = X_GB * X_BD.
class Tessellator final : public SimTK::DecorativeGeometryImplementation {
 public:
  Tessellator(const TessellationOptions& options, std::vector<TessItem>& out)
      : options_(options), out_(out) {}

  void setBody(const Transform& X_GB, int bodyId) {
    X_GB_ = X_GB;
    bodyId_ = bodyId;
  }

  void implementPointGeometry(const SimTK::DecorativePoint& g) override {
    if (!options_.drawLines) return;
    TessItem it = begin(g, Primitive::Points);
    it.v.push_back(makeVertex(P(g.getPoint()), Vec3(0, 0, 1)));
    it.size = g.getLineThickness() > 0 ? float(3 * g.getLineThickness()) : 4.f;
    finish(g, std::move(it));
  }

  void implementLineGeometry(const SimTK::DecorativeLine& g) override {
    if (!options_.drawLines) return;
    TessItem it = begin(g, Primitive::Lines);
    it.v.push_back(makeVertex(P(g.getPoint1()), Vec3(0, 0, 1)));
    it.v.push_back(makeVertex(P(g.getPoint2()), Vec3(0, 0, 1)));
    it.size = g.getLineThickness() > 0 ? float(g.getLineThickness()) : 1.5f;
    finish(g, std::move(it));
  }

  void implementBrickGeometry(const SimTK::DecorativeBrick& g) override {
    TessItem it = begin(g, Primitive::Triangles);
    const Vec3 h = g.getHalfLengths();
    for (int axis = 0; axis < 3; ++axis) {
      for (int sign = -1; sign <= 1; sign += 2) {
        const int a1 = (axis + 1) % 3;
        const int a2 = (axis + 2) % 3;
        Vec3 n(0);
        n[axis] = sign;
        Vec3 c[4];
        const double s1[4] = {-1, 1, 1, -1};
        const double s2[4] = {-1, -1, 1, 1};
        for (int k = 0; k < 4; ++k) {
          c[k][axis] = sign * h[axis];
          c[k][a1] = s1[k] * h[a1];
          c[k][a2] = s2[k] * h[a2];
        }
        const Vec3 nw = N(n);
        tri(it, P(c[0]), nw, P(c[1]), nw, P(c[2]), nw);
        tri(it, P(c[0]), nw, P(c[2]), nw, P(c[3]), nw);
      }
    }
    finish(g, std::move(it));
  }

  void implementCylinderGeometry(const SimTK::DecorativeCylinder& g) override {
    TessItem it = begin(g, Primitive::Triangles);
    const double h = g.getHalfHeight();
    addTube(it, Vec3(0, -h, 0), Vec3(0, 1, 0), 2 * h, g.getRadius(), true, true);
    finish(g, std::move(it));
  }

  void implementCircleGeometry(const SimTK::DecorativeCircle& g) override {
    TessItem it = begin(g, Primitive::Triangles);
    addDisk(it, Vec3(0), Vec3(0, 0, 1), g.getRadius());
    finish(g, std::move(it));
  }

  void implementSphereGeometry(const SimTK::DecorativeSphere& g) override {
    TessItem it = begin(g, Primitive::Triangles);
    const double r = g.getRadius();
    addEllipsoid(it, Vec3(r, r, r));
    finish(g, std::move(it));
  }

  void implementEllipsoidGeometry(const SimTK::DecorativeEllipsoid& g) override {
    TessItem it = begin(g, Primitive::Triangles);
    addEllipsoid(it, g.getRadii());
    finish(g, std::move(it));
  }

  void implementFrameGeometry(const SimTK::DecorativeFrame& g) override {
    if (!options_.drawFrames) return;
    const double len = g.getAxisLength();
    for (int axis = 0; axis < 3; ++axis) {
      TessItem it = begin(g, Primitive::Lines);
      Vec3 e(0);
      e[axis] = len;
      it.v.push_back(makeVertex(P(Vec3(0)), Vec3(0, 0, 1)));
      it.v.push_back(makeVertex(P(e), Vec3(0, 0, 1)));
      for (int k = 0; k < 3; ++k) it.rgba[k] = k == axis ? 0.9f : 0.1f;
      it.size = g.getLineThickness() > 0 ? float(g.getLineThickness()) : 2.f;
      finish(g, std::move(it));
    }
  }

  void implementTextGeometry(const SimTK::DecorativeText&) override {}  // no text

  void implementMeshGeometry(const SimTK::DecorativeMesh& g) override {
    TessItem it = begin(g, Primitive::Triangles);
    addMesh(it, g.getMesh());
    finish(g, std::move(it));
  }

  void implementMeshFileGeometry(const SimTK::DecorativeMeshFile& g) override {
    try {
      const SimTK::PolygonalMesh& mesh = g.getMesh();  // loads the file on first use
      TessItem it = begin(g, Primitive::Triangles);
      addMesh(it, mesh);
      finish(g, std::move(it));
    } catch (const std::exception&) {
      // an unreadable mesh file is skipped quietly, as a visualizer would
    }
  }

  void implementTorusGeometry(const SimTK::DecorativeTorus& g) override {
    TessItem it = begin(g, Primitive::Triangles);
    const double big = g.getTorusRadius();
    const double small = g.getTubeRadius();
    const int nu = segments(48);
    const int nv = segments(20);
    std::vector<TessVertex> grid;
    grid.reserve((nu + 1) * (nv + 1));
    for (int i = 0; i <= nu; ++i) {
      const double u = 2 * SimTK::Pi * i / nu;
      for (int j = 0; j <= nv; ++j) {
        const double v = 2 * SimTK::Pi * j / nv;
        const Vec3 n(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
        const Vec3 p((big + small * std::cos(v)) * std::cos(u),
                     (big + small * std::cos(v)) * std::sin(u), small * std::sin(v));
        grid.push_back(makeVertex(P(p), N(n)));
      }
    }
    addGrid(it, grid, nu, nv);
    finish(g, std::move(it));
  }

  void implementArrowGeometry(const SimTK::DecorativeArrow& g) override {
    TessItem it = begin(g, Primitive::Triangles);
    const Vec3 s = g.getStartPoint();
    const Vec3 e = g.getEndPoint();
    const double len = (e - s).norm();
    if (len > 0) {
      const Vec3 d = (e - s) / len;
      const double tip = std::min(std::max(g.getTipLength(), 0.0), len);
      const double shaft = len - tip;
      const double headRadius = 0.35 * (tip > 0 ? tip : 0.1 * len);
      if (shaft > 0) addTube(it, s, d, shaft, 0.35 * headRadius, true, false);
      if (tip > 0) addCone(it, s + shaft * d, d, tip, headRadius, true);
    }
    finish(g, std::move(it));
  }

  void implementConeGeometry(const SimTK::DecorativeCone& g) override {
    TessItem it = begin(g, Primitive::Triangles);
    // base centred at the origin, apex at origin + height * direction
    addCone(it, g.getOrigin(), Vec3(g.getDirection()), g.getHeight(), g.getBaseRadius(), true);
    finish(g, std::move(it));
  }

 private:
  // starts an item for g: pose, scale, colour, opacity, resolution
  TessItem begin(const SimTK::DecorativeGeometry& g, Primitive prim) {
    X_GD_ = X_GB_ * g.getTransform();
    const Vec3& s = g.getScaleFactors();
    for (int k = 0; k < 3; ++k) scale_[k] = s[k] > 0 ? s[k] : 1.0;  // -1 = default (1)
    resolution_ = (g.getResolution() > 0 ? g.getResolution() : 1.0) * options_.tessellation;
    TessItem it;
    it.prim = prim;
    it.bodyId = bodyId_;
    const Vec3& c = g.getColor();
    const Vec3 rgb = c[0] < 0 ? options_.defaultColor : c;
    for (int k = 0; k < 3; ++k) it.rgba[k] = float(std::min(std::max(rgb[k], 0.0), 1.0));
    it.rgba[3] = g.getOpacity() < 0 ? 1.f : float(std::min(g.getOpacity(), 1.0));
    return it;
  }

  // applies the representation (surface, wireframe, points) and keeps non-empty items
  void finish(const SimTK::DecorativeGeometry& g, TessItem&& it) {
    const auto rep = g.getRepresentation();
    if (it.prim == Primitive::Triangles && rep == SimTK::DecorativeGeometry::DrawWireframe) {
      std::vector<TessVertex> lines;
      lines.reserve(it.v.size() * 2);
      for (std::size_t t = 0; t + 2 < it.v.size(); t += 3) {
        for (int k = 0; k < 3; ++k) {
          lines.push_back(it.v[t + k]);
          lines.push_back(it.v[t + (k + 1) % 3]);
        }
      }
      it.v = std::move(lines);
      it.prim = Primitive::Lines;
      it.size = g.getLineThickness() > 0 ? float(g.getLineThickness()) : 1.f;
    } else if (it.prim == Primitive::Triangles && rep == SimTK::DecorativeGeometry::DrawPoints) {
      it.prim = Primitive::Points;
      it.size = g.getLineThickness() > 0 ? float(g.getLineThickness()) : 2.f;
    }
    if (!it.v.empty() && it.rgba[3] > 0) out_.push_back(std::move(it));
  }

  int segments(int base) const {
    return std::max(6, static_cast<int>(std::lround(base * resolution_)));
  }

  // local point -> W
  Vec3 P(const Vec3& p_D) const {
    return X_GD_ * Vec3(p_D[0] * scale_[0], p_D[1] * scale_[1], p_D[2] * scale_[2]);
  }
  // local normal -> W (inverse-transpose of the scale)
  Vec3 N(const Vec3& n_D) const {
    const Vec3 n = X_GD_.R() * Vec3(n_D[0] / scale_[0], n_D[1] / scale_[1], n_D[2] / scale_[2]);
    const double len = n.norm();
    return len > 0 ? n / len : Vec3(0, 0, 1);
  }

  // one W triangle, wound counter-clockwise about its vertex normals (outward faces front)
  static void tri(TessItem& it, const Vec3& p0, const Vec3& n0, const Vec3& p1, const Vec3& n1,
                  const Vec3& p2, const Vec3& n2) {
    const Vec3 g = SimTK::cross(p1 - p0, p2 - p0);
    if (g.normSqr() <= 1e-30) return;  // degenerate (e.g. at a pole)
    it.v.push_back(makeVertex(p0, n0));
    if (SimTK::dot(g, n0 + n1 + n2) >= 0) {
      it.v.push_back(makeVertex(p1, n1));
      it.v.push_back(makeVertex(p2, n2));
    } else {
      it.v.push_back(makeVertex(p2, n2));
      it.v.push_back(makeVertex(p1, n1));
    }
  }
  static void tri(TessItem& it, const TessVertex& a, const TessVertex& b, const TessVertex& c) {
    tri(it, toVec3(a.p), toVec3(a.n), toVec3(b.p), toVec3(b.n), toVec3(c.p), toVec3(c.n));
  }

  // (n1 + 1) x (n2 + 1) vertex grid (row-major in the first index) -> triangles
  static void addGrid(TessItem& it, const std::vector<TessVertex>& grid, int n1, int n2) {
    it.v.reserve(it.v.size() + std::size_t(6) * n1 * n2);
    for (int i = 0; i < n1; ++i) {
      for (int j = 0; j < n2; ++j) {
        const TessVertex& a = grid[i * (n2 + 1) + j];
        const TessVertex& b = grid[(i + 1) * (n2 + 1) + j];
        const TessVertex& c = grid[(i + 1) * (n2 + 1) + j + 1];
        const TessVertex& d = grid[i * (n2 + 1) + j + 1];
        tri(it, a, b, c);
        tri(it, a, c, d);
      }
    }
  }

  void addEllipsoid(TessItem& it, const Vec3& radii) {
    const int slices = segments(48);
    const int stacks = std::max(4, slices / 2);
    std::vector<TessVertex> grid;
    grid.reserve((stacks + 1) * (slices + 1));
    for (int i = 0; i <= stacks; ++i) {
      const double th = SimTK::Pi * i / stacks;
      for (int j = 0; j <= slices; ++j) {
        const double ph = 2 * SimTK::Pi * j / slices;
        const Vec3 d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
        const Vec3 p(radii[0] * d[0], radii[1] * d[1], radii[2] * d[2]);
        const Vec3 n(d[0] / radii[0], d[1] / radii[1], d[2] / radii[2]);
        grid.push_back(makeVertex(P(p), N(n)));
      }
    }
    addGrid(it, grid, stacks, slices);
  }

  // filled disk centred at c with normal n (local)
  void addDisk(TessItem& it, const Vec3& c, const Vec3& n, double radius) {
    Vec3 u, w;
    calcPerpendiculars(n, u, w);
    const int k = segments(48);
    const Vec3 nw = N(n);
    const Vec3 cw = P(c);
    for (int j = 0; j < k; ++j) {
      const double a0 = 2 * SimTK::Pi * j / k;
      const double a1 = 2 * SimTK::Pi * (j + 1) / k;
      const Vec3 q0 = c + radius * (std::cos(a0) * u + std::sin(a0) * w);
      const Vec3 q1 = c + radius * (std::cos(a1) * u + std::sin(a1) * w);
      tri(it, cw, nw, P(q0), nw, P(q1), nw);
    }
  }

  // cylinder from base point a along unit axis d, of length len (local)
  void addTube(TessItem& it, const Vec3& a, const Vec3& d, double len, double radius, bool capBase,
               bool capTop) {
    Vec3 u, w;
    calcPerpendiculars(d, u, w);
    const int k = segments(48);
    std::vector<TessVertex> grid;
    grid.reserve(2 * (k + 1));
    for (int i = 0; i <= 1; ++i) {
      for (int j = 0; j <= k; ++j) {
        const double ang = 2 * SimTK::Pi * j / k;
        const Vec3 radial = std::cos(ang) * u + std::sin(ang) * w;
        grid.push_back(makeVertex(P(a + i * len * d + radius * radial), N(radial)));
      }
    }
    addGrid(it, grid, 1, k);
    if (capBase) addDisk(it, a, -d, radius);
    if (capTop) addDisk(it, a + len * d, d, radius);
  }

  // cone with base centred at b, apex at b + height * d (local)
  void addCone(TessItem& it, const Vec3& b, const Vec3& d, double height, double radius, bool cap) {
    Vec3 u, w;
    calcPerpendiculars(d, u, w);
    const int k = segments(48);
    const Vec3 apex = P(b + height * d);
    auto sideNormal = [&](double ang) {
      const Vec3 radial = std::cos(ang) * u + std::sin(ang) * w;
      return N(height * radial + radius * d);
    };
    for (int j = 0; j < k; ++j) {
      const double a0 = 2 * SimTK::Pi * j / k;
      const double a1 = 2 * SimTK::Pi * (j + 1) / k;
      const Vec3 q0 = b + radius * (std::cos(a0) * u + std::sin(a0) * w);
      const Vec3 q1 = b + radius * (std::cos(a1) * u + std::sin(a1) * w);
      tri(it, P(q0), sideNormal(a0), P(q1), sideNormal(a1), apex, sideNormal(0.5 * (a0 + a1)));
    }
    if (cap) addDisk(it, b, -d, radius);
  }

  // polygon mesh: fan-triangulated faces, normals averaged over faces within a crease angle
  void addMesh(TessItem& it, const SimTK::PolygonalMesh& mesh) {
    const int nv = mesh.getNumVertices();
    const int nf = mesh.getNumFaces();
    if (nv == 0 || nf == 0) return;
    std::vector<Vec3> p(nv);
    for (int v = 0; v < nv; ++v) p[v] = P(mesh.getVertexPosition(v));

    // area-weighted face normals (Newell) and vertex -> face adjacency (CSR)
    std::vector<Vec3> faceN(nf);
    std::vector<Vec3> faceU(nf);
    std::vector<int> start(nv + 1, 0);
    for (int f = 0; f < nf; ++f) {
      const int k = mesh.getNumVerticesForFace(f);
      Vec3 n(0);
      for (int c = 0; c < k; ++c) {
        const Vec3& a = p[mesh.getFaceVertex(f, c)];
        const Vec3& b = p[mesh.getFaceVertex(f, (c + 1) % k)];
        n += SimTK::cross(a, b);
        ++start[mesh.getFaceVertex(f, c) + 1];
      }
      faceN[f] = 0.5 * n;
      const double len = n.norm();
      faceU[f] = len > 0 ? n / len : Vec3(0, 0, 1);
    }
    for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
    std::vector<int> adj(start[nv]);
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < nf; ++f) {
      const int k = mesh.getNumVerticesForFace(f);
      for (int c = 0; c < k; ++c) adj[fill[mesh.getFaceVertex(f, c)]++] = f;
    }

    const double cosCrease = std::cos(40.0 * SimTK::Pi / 180.0);
    std::vector<Vec3> cornerN;
    std::vector<int> cornerV;
    it.v.reserve(it.v.size() + std::size_t(3) * 2 * nf);
    for (int f = 0; f < nf; ++f) {
      const int k = mesh.getNumVerticesForFace(f);
      if (k < 3) continue;
      cornerN.assign(k, Vec3(0));
      cornerV.resize(k);
      for (int c = 0; c < k; ++c) {
        const int v = mesh.getFaceVertex(f, c);
        cornerV[c] = v;
        Vec3 n(0);
        for (int a = start[v]; a < start[v + 1]; ++a) {
          const int g = adj[a];
          if (SimTK::dot(faceU[g], faceU[f]) >= cosCrease) n += faceN[g];
        }
        const double len = n.norm();
        cornerN[c] = len > 0 ? n / len : faceU[f];
      }
      // keep the mesh's own winding: its face normal comes from it
      for (int c = 1; c + 1 < k; ++c) {
        const Vec3 g = SimTK::cross(p[cornerV[c]] - p[cornerV[0]], p[cornerV[c + 1]] - p[cornerV[0]]);
        if (g.normSqr() <= 1e-30) continue;
        it.v.push_back(makeVertex(p[cornerV[0]], cornerN[0]));
        it.v.push_back(makeVertex(p[cornerV[c]], cornerN[c]));
        it.v.push_back(makeVertex(p[cornerV[c + 1]], cornerN[c + 1]));
      }
    }
  }

  const TessellationOptions& options_;
  std::vector<TessItem>& out_;
  Transform X_GB_;
  Transform X_GD_;
  Vec3 scale_{1, 1, 1};
  double resolution_ = 1;
  int bodyId_ = 0;
};

}  // namespace

void appendTessellation(const SimTK::DecorativeGeometry& g, const Transform& X_GB, int bodyId,
                        const TessellationOptions& options, std::vector<TessItem>& out) {
  Tessellator tess(options, out);
  tess.setBody(X_GB, bodyId);
  g.implementGeometry(tess);
}

std::vector<TessItem> tessellateSystem(const SimTK::MultibodySystem& system,
                                       const SimTK::State& state,
                                       const TessellationOptions& options) {
  const SimTK::State* s = &state;
  SimTK::State realized;
  if (state.getSystemStage() < SimTK::Stage::Position) {
    realized = state;
    system.realize(realized, SimTK::Stage::Position);
    s = &realized;
  }
  SimTK::Array_<SimTK::DecorativeGeometry> geometry;
  system.calcDecorativeGeometryAndAppend(*s, SimTK::Stage::Topology, geometry);
  system.calcDecorativeGeometryAndAppend(*s, SimTK::Stage::Position, geometry);

  const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
  std::vector<TessItem> items;
  Tessellator tess(options, items);
  for (const SimTK::DecorativeGeometry& g : geometry) {
    const int id = g.getBodyId();
    Transform X_GB;  // identity: Ground, or geometry not attached to a body
    if (id > 0 && id < matter.getNumBodies()) {
      X_GB = matter.getMobilizedBody(SimTK::MobilizedBodyIndex(id)).getBodyTransform(*s);
    }
    tess.setBody(X_GB, id);
    g.implementGeometry(tess);
  }
  return items;
}

}  // namespace causact
