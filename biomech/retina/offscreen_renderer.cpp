#include "biomech/retina/offscreen_renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include "biomech/retina/tessellator.h"

namespace causact {
namespace {

using SimTK::Vec3;

constexpr int kMaxBufferSide = 8192;  // llvmpipe handles 16384; stay well below
constexpr double kPlaneTol = 1e-4;    // a vertex this close to the shadow plane lies on it [m]

TessVertex makeVertex(const Vec3& p, const Vec3& n) {
  return TessVertex{{float(p[0]), float(p[1]), float(p[2])},
                    {float(n[0]), float(n[1]), float(n[2])}};
}

Vec3 toVec3(const float* a) { return Vec3(a[0], a[1], a[2]); }

// the tessellation part of a render style
TessellationOptions tessellationOptions(const RenderStyle& style) {
  TessellationOptions o;
  o.defaultColor = style.defaultColor;
  o.drawLines = style.drawLines;
  o.drawFrames = style.drawFrames;
  o.tessellation = style.tessellation;
  return o;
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

void drawArrays(const std::vector<TessVertex>& v, GLenum mode, bool normals) {
  if (v.empty()) return;
  glVertexPointer(3, GL_FLOAT, sizeof(TessVertex), v[0].p);
  if (normals) glNormalPointer(GL_FLOAT, sizeof(TessVertex), v[0].n);
  glDrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
}

// clips triangle (a, b, c) to z >= zMin and appends the projection of the clipped polygon
// along the light's travel direction L (L_z < 0) onto the plane z = zPlane, as a fan
void appendShadow(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& L, double zPlane,
                  double zMin, std::vector<TessVertex>& out) {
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
    out.push_back(makeVertex(poly[0], up));
    out.push_back(makeVertex(poly[k], up));
    out.push_back(makeVertex(poly[k + 1], up));
  }
}

// supersampling factor per axis: style.supersample in [1, 8], reduced to fit kMaxBufferSide
int calcSupersample(const Camera& camera, const RenderStyle& style) {
  int ss = std::min(std::max(style.supersample, 1), 8);
  while (ss > 1 && (camera.width * ss > kMaxBufferSide || camera.height * ss > kMaxBufferSide)) --ss;
  return ss;
}

// clears colour, depth and stencil
void clearBuffers() {
  glDisable(GL_DITHER);
  glClearColor(0, 0, 0, 1);
  glClearDepth(1);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

// background gradient, top to bottom, in normalized device coordinates
void drawBackground(const RenderStyle& style) {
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
}

// unit direction from the scene towards the key light, W (style's, or the default)
Vec3 calcKeyLightDirection(const Camera& camera, const RenderStyle& style) {
  const CameraAxes ax = calcCameraAxes(camera);
  Vec3 toKey = style.keyLightDir_W;
  if (toKey.norm() == 0) toKey = -0.45 * ax.right_W - 0.55 * ax.forward_W + 1.0 * camera.up;
  if (toKey.norm() == 0) toKey = Vec3(0, 0, 1);
  toKey /= toKey.norm();
  return toKey;
}

// key and fill lights (directions in W, w = 0, set under the view matrix), ambient, material
void setupLights(const Camera& camera, const RenderStyle& style, const Vec3& toKey) {
  const CameraAxes ax = calcCameraAxes(camera);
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
}

// opaque surfaces, lit; with shadows, stencil = 1 marks visible table-plane pixels (receivers)
void drawOpaqueSurfaces(const std::vector<TessItem>& items, const RenderStyle& style,
                        bool shadows) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_STENCIL_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glEnable(GL_LIGHTING);
  std::vector<TessVertex> onPlane;
  std::vector<TessVertex> offPlane;
  for (const TessItem& it : items) {
    if (it.prim != Primitive::Triangles || it.rgba[3] < 1) continue;
    glColor4fv(it.rgba);
    if (!shadows) {
      glStencilFunc(GL_ALWAYS, 0, 0xFF);
      drawArrays(it.v, GL_TRIANGLES, true);
      continue;
    }
    onPlane.clear();
    offPlane.clear();
    for (std::size_t t = 0; t + 2 < it.v.size(); t += 3) {
      const TessVertex* v = &it.v[t];
      bool flat = true;
      for (int k = 0; k < 3; ++k) flat = flat && std::abs(v[k].p[2] - style.shadowPlaneZ) < kPlaneTol;
      const Vec3 g = SimTK::cross(toVec3(v[1].p) - toVec3(v[0].p), toVec3(v[2].p) - toVec3(v[0].p));
      std::vector<TessVertex>& dst = flat && g[2] > 0 ? onPlane : offPlane;
      dst.insert(dst.end(), v, v + 3);
    }
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    drawArrays(offPlane, GL_TRIANGLES, true);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    drawArrays(onPlane, GL_TRIANGLES, true);
  }
}

// lines and points, unlit; their sizes are in output pixels, scaled by the supersampling ss
void drawLinesAndPoints(const std::vector<TessItem>& items, int ss) {
  glDisable(GL_LIGHTING);
  glDisableClientState(GL_NORMAL_ARRAY);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  for (const TessItem& it : items) {
    if (it.prim == Primitive::Triangles) continue;
    glColor4fv(it.rgba);
    if (it.prim == Primitive::Lines) {
      glLineWidth(std::max(1.f, it.size * ss));
      drawArrays(it.v, GL_LINES, false);
    } else {
      glPointSize(std::max(1.f, it.size * ss));
      drawArrays(it.v, GL_POINTS, false);
    }
  }
}

// planar drop shadows of surfaces with opacity >= 0.5 along the light's travel direction L:
// darkens each visible table pixel at most once (stencil 1 -> 2)
void drawDropShadows(const std::vector<TessItem>& items, const Vec3& L, const RenderStyle& style) {
  std::vector<TessVertex> shadow;
  for (const TessItem& it : items) {
    if (it.prim != Primitive::Triangles || it.rgba[3] < 0.5f) continue;
    for (std::size_t t = 0; t + 2 < it.v.size(); t += 3) {
      appendShadow(toVec3(it.v[t].p), toVec3(it.v[t + 1].p), toVec3(it.v[t + 2].p), L,
                   style.shadowPlaneZ, style.shadowPlaneZ + kPlaneTol, shadow);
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

// translucent surfaces, lit, back to front (item centroid's distance from the eye);
// back faces before front faces
void drawTranslucentSurfaces(const std::vector<TessItem>& items, const Vec3& eye) {
  std::vector<std::pair<double, const TessItem*>> translucent;
  for (const TessItem& it : items) {
    if (it.prim != Primitive::Triangles || it.rgba[3] >= 1) continue;
    Vec3 c(0);
    for (const TessVertex& v : it.v) c += toVec3(v.p);
    c /= double(it.v.size());
    translucent.emplace_back((c - eye).norm(), &it);
  }
  std::sort(translucent.begin(), translucent.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  if (translucent.empty()) return;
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

// box-filters the (width * ss) x (height * ss) RGBA buffer (row 0 at the bottom) down to
// width x height, rows flipped so row 0 is the top
RgbImage readBackImage(const unsigned char* buf, int width, int height, int ss) {
  const int W = width * ss;
  const int H = height * ss;
  RgbImage img;
  img.width = width;
  img.height = height;
  img.rgb.resize(std::size_t(img.width) * img.height * 3);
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

// the red channel of the width x height RGBA buffer (row 0 at the bottom) thresholded at
// 127, rows flipped so row 0 is the top
std::vector<std::uint8_t> readBackMask(const unsigned char* buf, int w, int h) {
  std::vector<std::uint8_t> mask(std::size_t(w) * h);
  for (int y = 0; y < h; ++y) {
    const unsigned char* row = buf + std::size_t(h - 1 - y) * w * 4;
    for (int x = 0; x < w; ++x) mask[std::size_t(y) * w + x] = row[x * 4] > 127 ? 1 : 0;
  }
  return mask;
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
  const std::vector<TessItem> items = tessellateSystem(system, state, tessellationOptions(style));
  const int ss = calcSupersample(camera, style);
  impl_->makeCurrent(camera.width * ss, camera.height * ss);

  clearBuffers();
  drawBackground(style);
  loadCameraMatrices(camera, style.zNear, style.zFar);
  const Vec3 toKey = calcKeyLightDirection(camera, style);
  setupLights(camera, style, toKey);
  const bool shadows = style.shadows && toKey[2] > 0.05;
  drawOpaqueSurfaces(items, style, shadows);
  drawLinesAndPoints(items, ss);
  if (shadows) drawDropShadows(items, -toKey, style);
  glDisable(GL_STENCIL_TEST);
  drawTranslucentSurfaces(items, camera.eye);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glFinish();
  return readBackImage(impl_->buffer.data(), camera.width, camera.height, ss);
}

std::vector<std::uint8_t> OffscreenRenderer::renderMask(
    const SimTK::MultibodySystem& system, const SimTK::State& state, const Camera& camera,
    const std::vector<SimTK::MobilizedBodyIndex>& targetBodies) {
  checkSize(camera);
  RenderStyle style;
  style.drawLines = false;
  style.drawFrames = false;
  const std::vector<TessItem> items = tessellateSystem(system, state, tessellationOptions(style));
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
  for (const TessItem& it : items) {
    if (it.prim != Primitive::Triangles) continue;
    const bool target = targets.count(it.bodyId) > 0;
    if (!target && it.rgba[3] < 0.5f) continue;  // faint glass does not occlude
    glColor3ub(target ? 255 : 0, 0, 0);
    drawArrays(it.v, GL_TRIANGLES, false);
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glShadeModel(GL_SMOOTH);
  glFinish();

  return readBackMask(impl_->buffer.data(), w, h);
}

}  // namespace causact
