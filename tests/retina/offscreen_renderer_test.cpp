// OffscreenRenderer: shading, shadows, every primitive, orientation, determinism, timing.
#include "biomech/retina/offscreen_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "biomech/retina/png_writer.h"

namespace causact {
namespace {

using SimTK::MobilizedBodyIndex;
using SimTK::Transform;
using SimTK::Vec3;

// Ground plus bodies on Translation mobilizers (q = position of the body origin in W).
struct Scene {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};

  MobilizedBodyIndex add(const SimTK::DecorativeGeometry& g, const Transform& X_BD = Transform()) {
    SimTK::Body::Rigid body(SimTK::MassProperties(1, Vec3(0), SimTK::UnitInertia(1)));
    body.addDecoration(X_BD, g);
    SimTK::MobilizedBody::Translation mob(matter.Ground(), Transform(), body, Transform());
    return mob.getMobilizedBodyIndex();
  }
  SimTK::State init() { return system.realizeTopology(); }
  void place(SimTK::State& s, MobilizedBodyIndex b, const Vec3& p_W) {
    matter.getMobilizedBody(b).setQToFitTranslation(s, p_W);
    system.realize(s, SimTK::Stage::Position);
  }
};

double luminance(const RgbImage& img, int x, int y) {
  const std::uint8_t* p = &img.rgb[(std::size_t(y) * img.width + x) * 3];
  return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1, count = 0;
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};
Box boundingBox(const std::vector<std::uint8_t>& mask, int w, int h) {
  Box b;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!mask[std::size_t(y) * w + x]) continue;
      b.x0 = std::min(b.x0, x);
      b.x1 = std::max(b.x1, x);
      b.y0 = std::min(b.y0, y);
      b.y1 = std::max(b.y1, y);
      ++b.count;
    }
  }
  return b;
}

// camera above the origin looking down -z: image right = W x, image up = W y
Camera topDownCamera(int w = 200, int h = 200) {
  Camera cam;
  cam.eye = Vec3(0, 0, 1);
  cam.target = Vec3(0, 0, 0);
  cam.up = Vec3(0, 1, 0);
  cam.fovYDeg = 40;
  cam.width = w;
  cam.height = h;
  return cam;
}

TEST(OffscreenRenderer, ImageHasTheCamerasSize) {
  Scene scene;
  scene.add(SimTK::DecorativeSphere(0.05));
  SimTK::State s = scene.init();
  scene.system.realize(s, SimTK::Stage::Position);
  OffscreenRenderer renderer(64, 48);
  Camera cam;
  cam.width = 97;
  cam.height = 61;
  const RgbImage img = renderer.render(scene.system, s, cam);
  EXPECT_EQ(img.width, 97);
  EXPECT_EQ(img.height, 61);
  EXPECT_EQ(img.rgb.size(), 97u * 61u * 3u);
  EXPECT_EQ(renderer.renderMask(scene.system, s, cam, {}).size(), 97u * 61u);
  cam.width = 0;
  EXPECT_THROW(renderer.render(scene.system, s, cam), std::invalid_argument);
}

TEST(OffscreenRenderer, LitSphereIsShadedAndDiffersFromBackground) {
  Scene scene;
  const Vec3 colour(0.8, 0.3, 0.2);
  const MobilizedBodyIndex ball = scene.add(SimTK::DecorativeSphere(0.08).setColor(colour));
  SimTK::State s = scene.init();
  const Camera cam;  // key light comes from the camera's upper left
  scene.place(s, ball, cam.target);
  OffscreenRenderer renderer;
  RenderStyle style;
  style.shadows = false;
  const RgbImage img = renderer.render(scene.system, s, cam, style);
  const std::vector<std::uint8_t> mask = renderer.renderMask(scene.system, s, cam, {ball});
  const Box box = boundingBox(mask, cam.width, cam.height);
  ASSERT_GT(box.count, 100);
  const double cx = 0.5 * (box.x0 + box.x1);
  const double cy = 0.5 * (box.y0 + box.y1);

  // upper-left half (toward the key light) against lower-right half, inside the silhouette
  double sumLit = 0, sumDark = 0, lo = 255, hi = 0;
  int nLit = 0, nDark = 0;
  for (int y = 0; y < cam.height; ++y) {
    for (int x = 0; x < cam.width; ++x) {
      if (!mask[std::size_t(y) * cam.width + x]) continue;
      const double l = luminance(img, x, y);
      lo = std::min(lo, l);
      hi = std::max(hi, l);
      if ((x - cx) + (y - cy) < -2) {
        sumLit += l;
        ++nLit;
      } else if ((x - cx) + (y - cy) > 2) {
        sumDark += l;
        ++nDark;
      }
    }
  }
  ASSERT_GT(nLit, 0);
  ASSERT_GT(nDark, 0);
  EXPECT_GT(sumLit / nLit, sumDark / nDark + 15) << "lit " << sumLit / nLit << " dark " << sumDark / nDark;
  EXPECT_GT(hi - lo, 40);  // not flat

  // background: not the object's colour, and a vertical gradient
  const std::uint8_t* corner = &img.rgb[0];
  const double dist = std::abs(corner[0] - 255 * colour[0]) + std::abs(corner[1] - 255 * colour[1]) +
                      std::abs(corner[2] - 255 * colour[2]);
  EXPECT_GT(dist, 100);
  EXPECT_NE(luminance(img, 0, 0), luminance(img, 0, cam.height - 1));
}

TEST(OffscreenRenderer, ShadowsDarkenTheTableOnly) {
  Scene scene;
  scene.matter.Ground().addBodyDecoration(
      Transform(Vec3(0.3, 0, -0.01)),
      SimTK::DecorativeBrick(Vec3(0.5, 0.5, 0.01)).setColor(Vec3(0.7, 0.6, 0.5)));
  const MobilizedBodyIndex ball =
      scene.add(SimTK::DecorativeSphere(0.04).setColor(Vec3(0.2, 0.4, 0.8)));
  SimTK::State s = scene.init();
  scene.place(s, ball, Vec3(0.35, 0, 0.08));
  // an oblique view from behind, so the ball does not hide its own shadow
  Camera cam;
  cam.eye = Vec3(-0.10, 0.05, 0.60);
  cam.target = Vec3(0.35, 0.0, 0.05);
  cam.fovYDeg = 55.0;
  OffscreenRenderer renderer;
  RenderStyle on, off;
  off.shadows = false;
  const RgbImage a = renderer.render(scene.system, s, cam, on);
  const RgbImage b = renderer.render(scene.system, s, cam, off);
  const std::vector<std::uint8_t> ballMask = renderer.renderMask(scene.system, s, cam, {ball});
  int darker = 0, changedOnBall = 0, brighter = 0;
  for (int y = 0; y < cam.height; ++y) {
    for (int x = 0; x < cam.width; ++x) {
      const double d = luminance(a, x, y) - luminance(b, x, y);
      const bool onBall = ballMask[std::size_t(y) * cam.width + x] != 0;
      if (d < -15 && !onBall) ++darker;
      if (std::abs(d) > 3 && onBall) ++changedOnBall;
      if (d > 3) ++brighter;
    }
  }
  EXPECT_GT(darker, 50);
  EXPECT_LE(changedOnBall, 8);  // only antialiased silhouette pixels may differ
  EXPECT_EQ(brighter, 0);
}

TEST(OffscreenRenderer, EveryPrimitiveIsDrawn) {
  Scene scene;
  SimTK::PolygonalMesh mesh = SimTK::PolygonalMesh::createSphereMesh(0.03, 2);
  SimTK::PolygonalMesh boxMesh = SimTK::PolygonalMesh::createBrickMesh(Vec3(0.03, 0.02, 0.02));
  std::vector<SimTK::DecorativeGeometry> shapes = {
      SimTK::DecorativeBrick(Vec3(0.03)),
      SimTK::DecorativeCylinder(0.02, 0.03),
      SimTK::DecorativeSphere(0.03),
      SimTK::DecorativeEllipsoid(Vec3(0.04, 0.02, 0.03)),
      SimTK::DecorativeMesh(mesh),
      SimTK::DecorativeMesh(boxMesh),
      SimTK::DecorativeCircle(0.03),
      SimTK::DecorativeCone(Vec3(0), SimTK::UnitVec3(0, 0, 1), 0.05, 0.03),
      SimTK::DecorativeArrow(Vec3(-0.04, 0, 0), Vec3(0.04, 0, 0), 0.03),
      SimTK::DecorativeTorus(0.03, 0.01),
      SimTK::DecorativeSphere(0.03).setRepresentation(SimTK::DecorativeGeometry::DrawWireframe),
  };
  std::vector<MobilizedBodyIndex> bodies;
  for (const auto& g : shapes) bodies.push_back(scene.add(g));
  SimTK::State s = scene.init();
  const Camera cam = topDownCamera(320, 320);
  const int n = static_cast<int>(bodies.size());
  for (int i = 0; i < n; ++i) {
    scene.place(s, bodies[i], Vec3(-0.2 + 0.12 * (i % 4), -0.15 + 0.12 * (i / 4), 0));
  }
  OffscreenRenderer renderer;
  for (int i = 0; i + 1 < n; ++i) {  // all but the wireframe: surfaces count in the mask
    const std::vector<std::uint8_t> mask = renderer.renderMask(scene.system, s, cam, {bodies[i]});
    EXPECT_GT(boundingBox(mask, cam.width, cam.height).count, 30) << "shape " << i;
  }
  const std::vector<std::uint8_t> wire = renderer.renderMask(scene.system, s, cam, {bodies[n - 1]});
  EXPECT_EQ(boundingBox(wire, cam.width, cam.height).count, 0);  // lines do not count
  const RgbImage img = renderer.render(scene.system, s, cam);
  EXPECT_EQ(img.width, cam.width);
}

TEST(OffscreenRenderer, CylinderAxisIsLocalYAndScaleFactorsApply) {
  Scene scene;
  const MobilizedBodyIndex upright = scene.add(SimTK::DecorativeCylinder(0.01, 0.12));
  const MobilizedBodyIndex turned = scene.add(
      SimTK::DecorativeCylinder(0.01, 0.12),
      Transform(SimTK::Rotation(SimTK::Pi / 2, SimTK::ZAxis), Vec3(0)));
  const MobilizedBodyIndex stretched =
      scene.add(SimTK::DecorativeSphere(0.02).setScaleFactors(Vec3(3, 1, 1)));
  SimTK::State s = scene.init();
  scene.place(s, upright, Vec3(-0.15, 0, 0));
  scene.place(s, turned, Vec3(0.16, 0.15, 0));
  scene.place(s, stretched, Vec3(0.16, -0.15, 0));
  const Camera cam = topDownCamera();
  OffscreenRenderer renderer;
  const Box a = boundingBox(renderer.renderMask(scene.system, s, cam, {upright}), cam.width, cam.height);
  const Box b = boundingBox(renderer.renderMask(scene.system, s, cam, {turned}), cam.width, cam.height);
  const Box c = boundingBox(renderer.renderMask(scene.system, s, cam, {stretched}), cam.width, cam.height);
  EXPECT_GT(a.height(), 5 * a.width());  // along W y = image up
  EXPECT_GT(b.width(), 5 * b.height());  // rotated onto W x
  EXPECT_NEAR(double(c.width()) / c.height(), 3.0, 0.4);
  // the upright cylinder is left of centre, the others right of it
  EXPECT_LT(a.x1, cam.width / 2);
  EXPECT_GT(b.x0, cam.width / 2);
  EXPECT_LT(b.y1, cam.height / 2);  // W +y is image up (rows grow downward)
  EXPECT_GT(c.y0, cam.height / 2);
}

TEST(OffscreenRenderer, MasksAreDeterministicAcrossRenderersAndSizes) {
  Scene scene;
  const MobilizedBodyIndex ball = scene.add(SimTK::DecorativeSphere(0.03));
  const MobilizedBodyIndex wall = scene.add(SimTK::DecorativeBrick(Vec3(0.02, 0.05, 0.05)));
  SimTK::State s = scene.init();
  Camera cam;
  scene.place(s, ball, cam.target);
  // the wall hides part of the ball
  scene.place(s, wall, cam.eye + 0.6 * (cam.target - cam.eye) + Vec3(0, 0.06, 0));
  std::vector<std::uint8_t> first, second, reused;
  {
    OffscreenRenderer r1;
    first = r1.renderMask(scene.system, s, cam, {ball});
  }
  {
    OffscreenRenderer r2;
    second = r2.renderMask(scene.system, s, cam, {ball});
  }
  OffscreenRenderer r3;
  Camera big = cam;
  big.width = 320;
  big.height = 240;
  const std::vector<std::uint8_t> large = r3.renderMask(scene.system, s, big, {ball});
  r3.render(scene.system, s, big);  // a lit picture in between must not disturb masks
  reused = r3.renderMask(scene.system, s, cam, {ball});
  const int count = boundingBox(first, cam.width, cam.height).count;
  EXPECT_GT(count, 10);
  EXPECT_LT(count, boundingBox(r3.renderMask(scene.system, s, cam, {ball, wall}), cam.width,
                               cam.height).count);
  EXPECT_EQ(first, second);
  EXPECT_EQ(first, reused);
  EXPECT_NEAR(boundingBox(large, big.width, big.height).count, 4.0 * count, 0.25 * 4.0 * count);
}

// A paper-Figure-1-like scene; prints frame times (no timing assertions) and writes a PNG.
TEST(OffscreenRenderer, PrintsFrameTimesAndWritesAPicture) {
  Scene scene;
  SimTK::MobilizedBody& ground = scene.matter.Ground();
  ground.addBodyDecoration(Transform(Vec3(0.3, 0, -0.02)),
                           SimTK::DecorativeBrick(Vec3(0.45, 0.45, 0.02)).setColor(Vec3(0.72, 0.58, 0.42)));
  // upper arm, forearm and hand as Ground decorations
  const Vec3 shoulder(-0.05, 0.25, 0.30), elbow(0.10, 0.12, 0.18), wrist(0.26, 0.04, 0.12);
  auto limb = [&](const Vec3& a, const Vec3& b, double r, const Vec3& colour) {
    const Vec3 d = b - a;
    const Transform X(SimTK::Rotation(SimTK::UnitVec3(d), SimTK::YAxis), 0.5 * (a + b));
    ground.addBodyDecoration(X, SimTK::DecorativeCylinder(r, 0.5 * d.norm()).setColor(colour));
  };
  const Vec3 skin(0.85, 0.70, 0.60);
  limb(shoulder, elbow, 0.035, skin);
  limb(elbow, wrist, 0.028, skin);
  ground.addBodyDecoration(Transform(shoulder), SimTK::DecorativeSphere(0.045).setColor(skin));
  ground.addBodyDecoration(Transform(elbow), SimTK::DecorativeSphere(0.034).setColor(skin));
  ground.addBodyDecoration(
      Transform(SimTK::Rotation(SimTK::UnitVec3(wrist - elbow), SimTK::XAxis), wrist + Vec3(0.03, -0.01, -0.005)),
      SimTK::DecorativeBrick(Vec3(0.045, 0.03, 0.012)).setColor(skin));
  // objects: target cylinder, a lever, a translucent box, a ball
  const MobilizedBodyIndex target =
      scene.add(SimTK::DecorativeCylinder(0.035, 0.06).setColor(Vec3(0.80, 0.20, 0.15)),
                Transform(SimTK::Rotation(SimTK::Pi / 2, SimTK::XAxis), Vec3(0)));
  ground.addBodyDecoration(Transform(Vec3(0.45, -0.20, 0.015)),
                           SimTK::DecorativeBrick(Vec3(0.12, 0.015, 0.015)).setColor(Vec3(0.25, 0.45, 0.75)));
  ground.addBodyDecoration(Transform(Vec3(0.20, -0.25, 0.05)),
                           SimTK::DecorativeBrick(Vec3(0.05)).setColor(Vec3(0.3, 0.7, 0.4)).setOpacity(0.5));
  ground.addBodyDecoration(Transform(Vec3(0.55, 0.15, 0.04)),
                           SimTK::DecorativeSphere(0.04).setColor(Vec3(0.9, 0.75, 0.2)));
  SimTK::State s = scene.init();
  scene.place(s, target, Vec3(0.38, 0.02, 0.06));

  OffscreenRenderer renderer;
  using Clock = std::chrono::steady_clock;
  for (const auto& size : {std::pair<int, int>{160, 120}, std::pair<int, int>{800, 600}}) {
    Camera cam;
    cam.eye = Vec3(-0.30, -0.55, 0.55);
    cam.target = Vec3(0.25, 0.0, 0.05);
    cam.fovYDeg = 45;
    cam.width = size.first;
    cam.height = size.second;
    const int frames = size.first > 200 ? 3 : 20;
    renderer.render(scene.system, s, cam);  // warm up
    auto t0 = Clock::now();
    RgbImage img;
    for (int k = 0; k < frames; ++k) img = renderer.render(scene.system, s, cam);
    auto t1 = Clock::now();
    std::vector<std::uint8_t> mask;
    for (int k = 0; k < frames; ++k) mask = renderer.renderMask(scene.system, s, cam, {target});
    auto t2 = Clock::now();
    const double msRender = std::chrono::duration<double, std::milli>(t1 - t0).count() / frames;
    const double msMask = std::chrono::duration<double, std::milli>(t2 - t1).count() / frames;
    std::printf("[ timing ] %dx%d: render %.2f ms/frame, renderMask %.2f ms/frame\n", cam.width,
                cam.height, msRender, msMask);
    EXPECT_GT(boundingBox(mask, cam.width, cam.height).count, 0);
    const std::string path = ::testing::TempDir() + "retina_demo_" + std::to_string(cam.width) + ".png";
    writePng(path, img);
    std::printf("[ picture] %s\n", path.c_str());
  }
}

}  // namespace
}  // namespace causact
