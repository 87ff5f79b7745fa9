#include "biomech/retina/offscreen_renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <utility>

namespace causact {
namespace {

using SimTK::Transform;
using SimTK::Vec3;

// one vertex of a world-space primitive: position and unit normal, W
struct Vtx {
  float p[3];
  float n[3];
};

enum class Prim { Triangles, Lines, Points };

// one decoration tessellated in W, with its appearance
struct Item {
  Prim prim = Prim::Triangles;
  std::vector<Vtx> v;  // 3 per triangle, 2 per line, 1 per point
  float rgba[4] = {1, 1, 1, 1};
  int bodyId = 0;
  float size = 1;  // line width or point size [output px]
};

constexpr int kMaxBufferSide = 8192;  // llvmpipe handles 16384; stay well below

Vtx makeVtx(const Vec3& p, const Vec3& n) {
  return Vtx{{float(p[0]), float(p[1]), float(p[2])}, {float(n[0]), float(n[1]), float(n[2])}};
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
  Tessellator(const RenderStyle& style, std::vector<Item>& out) : style_(style), out_(out) {}

  void setBody(const Transform& X_GB, int bodyId) {
    X_GB_ = X_GB;
    bodyId_ = bodyId;
  }

  void implementPointGeometry(const SimTK::DecorativePoint& g) override {
    if (!style_.drawLines) return;
    Item it = begin(g, Prim::Points);
    it.v.push_back(makeVtx(P(g.getPoint()), Vec3(0, 0, 1)));
    it.size = g.getLineThickness() > 0 ? float(3 * g.getLineThickness()) : 4.f;
    finish(g, std::move(it));
  }

  void implementLineGeometry(const SimTK::DecorativeLine& g) override {
    if (!style_.drawLines) return;
    Item it = begin(g, Prim::Lines);
    it.v.push_back(makeVtx(P(g.getPoint1()), Vec3(0, 0, 1)));
    it.v.push_back(makeVtx(P(g.getPoint2()), Vec3(0, 0, 1)));
    it.size = g.getLineThickness() > 0 ? float(g.getLineThickness()) : 1.5f;
    finish(g, std::move(it));
  }

  void implementBrickGeometry(const SimTK::DecorativeBrick& g) override {
    Item it = begin(g, Prim::Triangles);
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
    Item it = begin(g, Prim::Triangles);
    const double h = g.getHalfHeight();
    addTube(it, Vec3(0, -h, 0), Vec3(0, 1, 0), 2 * h, g.getRadius(), true, true);
    finish(g, std::move(it));
  }

  void implementCircleGeometry(const SimTK::DecorativeCircle& g) override {
    Item it = begin(g, Prim::Triangles);
    addDisk(it, Vec3(0), Vec3(0, 0, 1), g.getRadius());
    finish(g, std::move(it));
  }

  void implementSphereGeometry(const SimTK::DecorativeSphere& g) override {
    Item it = begin(g, Prim::Triangles);
    const double r = g.getRadius();
    addEllipsoid(it, Vec3(r, r, r));
    finish(g, std::move(it));
  }

  void implementEllipsoidGeometry(const SimTK::DecorativeEllipsoid& g) override {
    Item it = begin(g, Prim::Triangles);
    addEllipsoid(it, g.getRadii());
    finish(g, std::move(it));
  }

  void implementFrameGeometry(const SimTK::DecorativeFrame& g) override {
    if (!style_.drawFrames) return;
    const double len = g.getAxisLength();
    for (int axis = 0; axis < 3; ++axis) {
      Item it = begin(g, Prim::Lines);
      Vec3 e(0);
      e[axis] = len;
      it.v.push_back(makeVtx(P(Vec3(0)), Vec3(0, 0, 1)));
      it.v.push_back(makeVtx(P(e), Vec3(0, 0, 1)));
      for (int k = 0; k < 3; ++k) it.rgba[k] = k == axis ? 0.9f : 0.1f;
      it.size = g.getLineThickness() > 0 ? float(g.getLineThickness()) : 2.f;
      finish(g, std::move(it));
    }
  }

  void implementTextGeometry(const SimTK::DecorativeText&) override {}  // no text

  void implementMeshGeometry(const SimTK::DecorativeMesh& g) override {
    Item it = begin(g, Prim::Triangles);
    addMesh(it, g.getMesh());
    finish(g, std::move(it));
  }

  void implementMeshFileGeometry(const SimTK::DecorativeMeshFile& g) override {
    try {
      const SimTK::PolygonalMesh& mesh = g.getMesh();  // loads the file on first use
      Item it = begin(g, Prim::Triangles);
      addMesh(it, mesh);
      finish(g, std::move(it));
    } catch (const std::exception&) {
      // an unreadable mesh file is skipped quietly, as a visualizer would
    }
  }

  void implementTorusGeometry(const SimTK::DecorativeTorus& g) override {
    Item it = begin(g, Prim::Triangles);
    const double big = g.getTorusRadius();
    const double small = g.getTubeRadius();
    const int nu = segments(48);
    const int nv = segments(20);
    std::vector<Vtx> grid;
    grid.reserve((nu + 1) * (nv + 1));
    for (int i = 0; i <= nu; ++i) {
      const double u = 2 * SimTK::Pi * i / nu;
      for (int j = 0; j <= nv; ++j) {
        const double v = 2 * SimTK::Pi * j / nv;
        const Vec3 n(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
        const Vec3 p((big + small * std::cos(v)) * std::cos(u),
                     (big + small * std::cos(v)) * std::sin(u), small * std::sin(v));
        grid.push_back(makeVtx(P(p), N(n)));
      }
    }
    addGrid(it, grid, nu, nv);
    finish(g, std::move(it));
  }

  void implementArrowGeometry(const SimTK::DecorativeArrow& g) override {
    Item it = begin(g, Prim::Triangles);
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
    Item it = begin(g, Prim::Triangles);
    // base centred at the origin, apex at origin + height * direction
    addCone(it, g.getOrigin(), Vec3(g.getDirection()), g.getHeight(), g.getBaseRadius(), true);
    finish(g, std::move(it));
  }

 private:
  // starts an item for g: pose, scale, colour, opacity, resolution
  Item begin(const SimTK::DecorativeGeometry& g, Prim prim) {
    X_GD_ = X_GB_ * g.getTransform();
    const Vec3& s = g.getScaleFactors();
    for (int k = 0; k < 3; ++k) scale_[k] = s[k] > 0 ? s[k] : 1.0;  // -1 = default (1)
    resolution_ = (g.getResolution() > 0 ? g.getResolution() : 1.0) * style_.tessellation;
    Item it;
    it.prim = prim;
    it.bodyId = bodyId_;
    const Vec3& c = g.getColor();
    const Vec3 rgb = c[0] < 0 ? style_.defaultColor : c;
    for (int k = 0; k < 3; ++k) it.rgba[k] = float(std::min(std::max(rgb[k], 0.0), 1.0));
    it.rgba[3] = g.getOpacity() < 0 ? 1.f : float(std::min(g.getOpacity(), 1.0));
    return it;
  }

  // applies the representation (surface, wireframe, points) and keeps non-empty items
  void finish(const SimTK::DecorativeGeometry& g, Item&& it) {
    const auto rep = g.getRepresentation();
    if (it.prim == Prim::Triangles && rep == SimTK::DecorativeGeometry::DrawWireframe) {
      std::vector<Vtx> lines;
      lines.reserve(it.v.size() * 2);
      for (std::size_t t = 0; t + 2 < it.v.size(); t += 3) {
        for (int k = 0; k < 3; ++k) {
          lines.push_back(it.v[t + k]);
          lines.push_back(it.v[t + (k + 1) % 3]);
        }
      }
      it.v = std::move(lines);
      it.prim = Prim::Lines;
      it.size = g.getLineThickness() > 0 ? float(g.getLineThickness()) : 1.f;
    } else if (it.prim == Prim::Triangles && rep == SimTK::DecorativeGeometry::DrawPoints) {
      it.prim = Prim::Points;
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
  static void tri(Item& it, const Vec3& p0, const Vec3& n0, const Vec3& p1, const Vec3& n1,
                  const Vec3& p2, const Vec3& n2) {
    const Vec3 g = SimTK::cross(p1 - p0, p2 - p0);
    if (g.normSqr() <= 1e-30) return;  // degenerate (e.g. at a pole)
    it.v.push_back(makeVtx(p0, n0));
    if (SimTK::dot(g, n0 + n1 + n2) >= 0) {
      it.v.push_back(makeVtx(p1, n1));
      it.v.push_back(makeVtx(p2, n2));
    } else {
      it.v.push_back(makeVtx(p2, n2));
      it.v.push_back(makeVtx(p1, n1));
    }
  }
  static void tri(Item& it, const Vtx& a, const Vtx& b, const Vtx& c) {
    tri(it, toVec3(a.p), toVec3(a.n), toVec3(b.p), toVec3(b.n), toVec3(c.p), toVec3(c.n));
  }

  // (n1 + 1) x (n2 + 1) vertex grid (row-major in the first index) -> triangles
  static void addGrid(Item& it, const std::vector<Vtx>& grid, int n1, int n2) {
    it.v.reserve(it.v.size() + std::size_t(6) * n1 * n2);
    for (int i = 0; i < n1; ++i) {
      for (int j = 0; j < n2; ++j) {
        const Vtx& a = grid[i * (n2 + 1) + j];
        const Vtx& b = grid[(i + 1) * (n2 + 1) + j];
        const Vtx& c = grid[(i + 1) * (n2 + 1) + j + 1];
        const Vtx& d = grid[i * (n2 + 1) + j + 1];
        tri(it, a, b, c);
        tri(it, a, c, d);
      }
    }
  }

  void addEllipsoid(Item& it, const Vec3& radii) {
    const int slices = segments(48);
    const int stacks = std::max(4, slices / 2);
    std::vector<Vtx> grid;
    grid.reserve((stacks + 1) * (slices + 1));
    for (int i = 0; i <= stacks; ++i) {
      const double th = SimTK::Pi * i / stacks;
      for (int j = 0; j <= slices; ++j) {
        const double ph = 2 * SimTK::Pi * j / slices;
        const Vec3 d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
        const Vec3 p(radii[0] * d[0], radii[1] * d[1], radii[2] * d[2]);
        const Vec3 n(d[0] / radii[0], d[1] / radii[1], d[2] / radii[2]);
        grid.push_back(makeVtx(P(p), N(n)));
      }
    }
    addGrid(it, grid, stacks, slices);
  }

  // filled disk centred at c with normal n (local)
  void addDisk(Item& it, const Vec3& c, const Vec3& n, double radius) {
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
  void addTube(Item& it, const Vec3& a, const Vec3& d, double len, double radius, bool capBase,
               bool capTop) {
    Vec3 u, w;
    calcPerpendiculars(d, u, w);
    const int k = segments(48);
    std::vector<Vtx> grid;
    grid.reserve(2 * (k + 1));
    for (int i = 0; i <= 1; ++i) {
      for (int j = 0; j <= k; ++j) {
        const double ang = 2 * SimTK::Pi * j / k;
        const Vec3 radial = std::cos(ang) * u + std::sin(ang) * w;
        grid.push_back(makeVtx(P(a + i * len * d + radius * radial), N(radial)));
      }
    }
    addGrid(it, grid, 1, k);
    if (capBase) addDisk(it, a, -d, radius);
    if (capTop) addDisk(it, a + len * d, d, radius);
  }

  // cone with base centred at b, apex at b + height * d (local)
  void addCone(Item& it, const Vec3& b, const Vec3& d, double height, double radius, bool cap) {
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
  void addMesh(Item& it, const SimTK::PolygonalMesh& mesh) {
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
        it.v.push_back(makeVtx(p[cornerV[0]], cornerN[0]));
        it.v.push_back(makeVtx(p[cornerV[c]], cornerN[c]));
        it.v.push_back(makeVtx(p[cornerV[c + 1]], cornerN[c + 1]));
      }
    }
  }

  const RenderStyle& style_;
  std::vector<Item>& out_;
  Transform X_GB_;
  Transform X_GD_;
  Vec3 scale_{1, 1, 1};
  double resolution_ = 1;
  int bodyId_ = 0;
};

// tessellates every decoration of the system, posed in Ground, for the given state
std::vector<Item> collectItems(const SimTK::MultibodySystem& system, const SimTK::State& state,
                               const RenderStyle& style) {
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
  std::vector<Item> items;
  Tessellator tess(style, items);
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

void checkSize(const Camera& camera) {
  if (camera.width <= 0 || camera.height <= 0 || camera.width > kMaxBufferSide ||
      camera.height > kMaxBufferSide) {
    throw std::invalid_argument("OffscreenRenderer: bad image size " +
                                std::to_string(camera.width) + "x" +
                                std::to_string(camera.height));
  }
}

// loads the projection (perspective) and modelview (view from the eye) matrices
void loadCameraMatrices(const Camera& camera, double zNear, double zFar) {
  const CameraAxes ax = calcCameraAxes(camera);
  const double top = zNear * std::tan(0.5 * camera.fovYDeg * SimTK::Pi / 180.0);
  const double right = top * camera.width / camera.height;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-right, right, -top, top, zNear, zFar);

  const Vec3& e = camera.eye;
  const Vec3& r = ax.right_W;
  const Vec3& u = ax.up_W;
  const Vec3& f = ax.forward_W;
  // rows: right, up, -forward (GL looks down -z); column-major
  const GLdouble m[16] = {r[0], u[0], -f[0], 0,  r[1], u[1], -f[1], 0,
                          r[2], u[2], -f[2], 0,  -SimTK::dot(r, e), -SimTK::dot(u, e),
                          SimTK::dot(f, e),  1};
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(m);
}

void drawArrays(const std::vector<Vtx>& v, GLenum mode, bool normals) {
  if (v.empty()) return;
  glVertexPointer(3, GL_FLOAT, sizeof(Vtx), v[0].p);
  if (normals) glNormalPointer(GL_FLOAT, sizeof(Vtx), v[0].n);
  glDrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
}

// clips triangle (a, b, c) to z >= zMin and appends the projection of the clipped polygon
// along the light's travel direction L (L_z < 0) onto the plane z = zPlane, as a fan
void appendShadow(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& L, double zPlane,
                  double zMin, std::vector<Vtx>& out) {
  const Vec3 in[3] = {a, b, c};
  Vec3 poly[4];
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const Vec3& p = in[k];
    const Vec3& q = in[(k + 1) % 3];
    const bool pIn = p[2] >= zMin;
    const bool qIn = q[2] >= zMin;
    if (pIn) poly[n++] = p;
    if (pIn != qIn) poly[n++] = p + (zMin - p[2]) / (q[2] - p[2]) * (q - p);
  }
  if (n < 3) return;
  for (int k = 0; k < n; ++k) {
    poly[k] = poly[k] - ((poly[k][2] - zPlane) / L[2]) * L;
    poly[k][2] = zPlane;
  }
  const Vec3 up(0, 0, 1);
  for (int k = 1; k + 1 < n; ++k) {
    out.push_back(makeVtx(poly[0], up));
    out.push_back(makeVtx(poly[k], up));
    out.push_back(makeVtx(poly[k + 1], up));
  }
}

}  // namespace

struct OffscreenRenderer::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;  // RGBA8, row 0 at the bottom

  void makeCurrent(int w, int h) {
    const std::size_t need = std::size_t(w) * h * 4;
    if (buffer.size() < need) buffer.resize(need);
    if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
      throw std::runtime_error("OffscreenRenderer: OSMesaMakeCurrent failed for " +
                               std::to_string(w) + "x" + std::to_string(h));
    }
    glViewport(0, 0, w, h);
  }
};

OffscreenRenderer::OffscreenRenderer() : impl_(std::make_unique<Impl>()) {
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OffscreenRenderer: cannot create an OSMesa context");
}

OffscreenRenderer::OffscreenRenderer(int width, int height) : OffscreenRenderer() {
  if (width > 0 && height > 0) impl_->buffer.reserve(std::size_t(width) * height * 4);
}

OffscreenRenderer::~OffscreenRenderer() {
  if (impl_ && impl_->ctx) {
    if (OSMesaGetCurrentContext() == impl_->ctx) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(impl_->ctx);
  }
}

OffscreenRenderer::OffscreenRenderer(OffscreenRenderer&&) noexcept = default;
OffscreenRenderer& OffscreenRenderer::operator=(OffscreenRenderer&&) noexcept = default;

RgbImage OffscreenRenderer::render(const SimTK::MultibodySystem& system,
                                   const SimTK::State& state, const Camera& camera,
                                   const RenderStyle& style) {
  checkSize(camera);
  const std::vector<Item> items = collectItems(system, state, style);

  int ss = std::min(std::max(style.supersample, 1), 8);
  while (ss > 1 && (camera.width * ss > kMaxBufferSide || camera.height * ss > kMaxBufferSide)) --ss;
  const int W = camera.width * ss;
  const int H = camera.height * ss;
  impl_->makeCurrent(W, H);

  glDisable(GL_DITHER);
  glClearColor(0, 0, 0, 1);
  glClearDepth(1);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

  // background gradient, top to bottom
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_STENCIL_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glShadeModel(GL_SMOOTH);
  glBegin(GL_QUADS);
  glColor3d(style.backgroundBottom[0], style.backgroundBottom[1], style.backgroundBottom[2]);
  glVertex2d(-1, -1);
  glVertex2d(1, -1);
  glColor3d(style.backgroundTop[0], style.backgroundTop[1], style.backgroundTop[2]);
  glVertex2d(1, 1);
  glVertex2d(-1, 1);
  glEnd();

  loadCameraMatrices(camera, style.zNear, style.zFar);

  // lights are directions in W (w = 0), set under the view matrix
  const CameraAxes ax = calcCameraAxes(camera);
  Vec3 toKey = style.keyLightDir_W;
  if (toKey.norm() == 0) toKey = -0.45 * ax.right_W - 0.55 * ax.forward_W + 1.0 * camera.up;
  if (toKey.norm() == 0) toKey = Vec3(0, 0, 1);
  toKey /= toKey.norm();
  Vec3 toFill = 0.8 * ax.right_W - 0.6 * ax.forward_W - 0.1 * ax.up_W;
  toFill /= toFill.norm();
  const GLfloat key[4] = {GLfloat(toKey[0]), GLfloat(toKey[1]), GLfloat(toKey[2]), 0};
  const GLfloat fill[4] = {GLfloat(toFill[0]), GLfloat(toFill[1]), GLfloat(toFill[2]), 0};
  const GLfloat kd = GLfloat(style.keyLight);
  const GLfloat fd = GLfloat(style.fillLight);
  const GLfloat sp = GLfloat(style.specular);
  const GLfloat am = GLfloat(style.ambient);
  const GLfloat keyDiffuse[4] = {kd, kd, GLfloat(0.97 * kd), 1};
  const GLfloat fillDiffuse[4] = {GLfloat(0.95 * fd), GLfloat(0.97 * fd), fd, 1};
  const GLfloat keySpecular[4] = {sp, sp, sp, 1};
  const GLfloat none[4] = {0, 0, 0, 1};
  const GLfloat ambient[4] = {am, am, am, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, key);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, keyDiffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, keySpecular);
  glLightfv(GL_LIGHT0, GL_AMBIENT, none);
  glLightfv(GL_LIGHT1, GL_POSITION, fill);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fillDiffuse);
  glLightfv(GL_LIGHT1, GL_SPECULAR, none);
  glLightfv(GL_LIGHT1, GL_AMBIENT, none);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  const GLfloat matSpecular[4] = {1, 1, 1, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, matSpecular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.f);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);

  // opaque surfaces; stencil = 1 marks visible table-plane pixels (shadow receivers)
  const bool shadows = style.shadows && toKey[2] > 0.05;
  const double planeTol = 1e-4;  // [m]
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_STENCIL_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glEnable(GL_LIGHTING);
  std::vector<Vtx> onPlane;
  std::vector<Vtx> offPlane;
  for (const Item& it : items) {
    if (it.prim != Prim::Triangles || it.rgba[3] < 1) continue;
    glColor4fv(it.rgba);
    if (!shadows) {
      glStencilFunc(GL_ALWAYS, 0, 0xFF);
      drawArrays(it.v, GL_TRIANGLES, true);
      continue;
    }
    onPlane.clear();
    offPlane.clear();
    for (std::size_t t = 0; t + 2 < it.v.size(); t += 3) {
      const Vtx* v = &it.v[t];
      bool flat = true;
      for (int k = 0; k < 3; ++k) flat = flat && std::abs(v[k].p[2] - style.shadowPlaneZ) < planeTol;
      const Vec3 g = SimTK::cross(toVec3(v[1].p) - toVec3(v[0].p), toVec3(v[2].p) - toVec3(v[0].p));
      std::vector<Vtx>& dst = flat && g[2] > 0 ? onPlane : offPlane;
      dst.insert(dst.end(), v, v + 3);
    }
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    drawArrays(offPlane, GL_TRIANGLES, true);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    drawArrays(onPlane, GL_TRIANGLES, true);
  }

  // lines and points, unlit
  glDisable(GL_LIGHTING);
  glDisableClientState(GL_NORMAL_ARRAY);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  for (const Item& it : items) {
    if (it.prim == Prim::Triangles) continue;
    glColor4fv(it.rgba);
    if (it.prim == Prim::Lines) {
      glLineWidth(std::max(1.f, it.size * ss));
      drawArrays(it.v, GL_LINES, false);
    } else {
      glPointSize(std::max(1.f, it.size * ss));
      drawArrays(it.v, GL_POINTS, false);
    }
  }

  // planar drop shadows: darken each visible table pixel at most once (stencil 1 -> 2)
  if (shadows) {
    const Vec3 L = -toKey;
    std::vector<Vtx> shadow;
    for (const Item& it : items) {
      if (it.prim != Prim::Triangles || it.rgba[3] < 0.5f) continue;
      for (std::size_t t = 0; t + 2 < it.v.size(); t += 3) {
        appendShadow(toVec3(it.v[t].p), toVec3(it.v[t + 1].p), toVec3(it.v[t + 2].p), L,
                     style.shadowPlaneZ, style.shadowPlaneZ + planeTol, shadow);
      }
    }
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glColor4f(0.05f, 0.05f, 0.1f, GLfloat(style.shadowOpacity));
    drawArrays(shadow, GL_TRIANGLES, false);
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
  }
  glDisable(GL_STENCIL_TEST);

  // translucent surfaces, back to front; back faces before front faces
  std::vector<std::pair<double, const Item*>> translucent;
  for (const Item& it : items) {
    if (it.prim != Prim::Triangles || it.rgba[3] >= 1) continue;
    Vec3 c(0);
    for (const Vtx& v : it.v) c += toVec3(v.p);
    c /= double(it.v.size());
    translucent.emplace_back((c - camera.eye).norm(), &it);
  }
  std::sort(translucent.begin(), translucent.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  if (!translucent.empty()) {
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnable(GL_LIGHTING);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glEnable(GL_CULL_FACE);
    for (const auto& entry : translucent) {
      glColor4fv(entry.second->rgba);
      for (GLenum cull : {GL_FRONT, GL_BACK}) {
        glCullFace(cull);
        drawArrays(entry.second->v, GL_TRIANGLES, true);
      }
    }
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glFinish();

  // box-filter ss x ss samples; flip rows so row 0 is the top
  RgbImage img;
  img.width = camera.width;
  img.height = camera.height;
  img.rgb.resize(std::size_t(img.width) * img.height * 3);
  const unsigned char* buf = impl_->buffer.data();
  const int n = ss * ss;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < ss; ++dy) {
        const int by = H - 1 - (y * ss + dy);
        const unsigned char* row = buf + (std::size_t(by) * W + std::size_t(x) * ss) * 4;
        for (int dx = 0; dx < ss; ++dx) {
          for (int k = 0; k < 3; ++k) sum[k] += row[dx * 4 + k];
        }
      }
      std::uint8_t* out = &img.rgb[(std::size_t(y) * img.width + x) * 3];
      for (int k = 0; k < 3; ++k) out[k] = std::uint8_t((sum[k] + n / 2) / n);
    }
  }
  return img;
}

std::vector<std::uint8_t> OffscreenRenderer::renderMask(
    const SimTK::MultibodySystem& system, const SimTK::State& state, const Camera& camera,
    const std::vector<SimTK::MobilizedBodyIndex>& targetBodies) {
  checkSize(camera);
  RenderStyle style;
  style.drawLines = false;
  style.drawFrames = false;
  const std::vector<Item> items = collectItems(system, state, style);
  std::unordered_set<int> targets;
  for (SimTK::MobilizedBodyIndex b : targetBodies) targets.insert(int(b));

  const int w = camera.width;
  const int h = camera.height;
  impl_->makeCurrent(w, h);
  glDisable(GL_DITHER);
  glDisable(GL_LIGHTING);
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);
  glShadeModel(GL_FLAT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glClearColor(0, 0, 0, 1);
  glClearDepth(1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  loadCameraMatrices(camera, style.zNear, style.zFar);
  glEnableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  for (const Item& it : items) {
    if (it.prim != Prim::Triangles) continue;
    const bool target = targets.count(it.bodyId) > 0;
    if (!target && it.rgba[3] < 0.5f) continue;  // faint glass does not occlude
    glColor3ub(target ? 255 : 0, 0, 0);
    drawArrays(it.v, GL_TRIANGLES, false);
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glShadeModel(GL_SMOOTH);
  glFinish();

  std::vector<std::uint8_t> mask(std::size_t(w) * h);
  const unsigned char* buf = impl_->buffer.data();
  for (int y = 0; y < h; ++y) {
    const unsigned char* row = buf + std::size_t(h - 1 - y) * w * 4;
    for (int x = 0; x < w; ++x) mask[std::size_t(y) * w + x] = row[x * 4] > 127 ? 1 : 0;
  }
  return mask;
}

}  // namespace causact
