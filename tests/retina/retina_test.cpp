// The simulated retina against the pinhole model, monotonicity, depth and occlusion.
#include "biomech/retina/retina.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

namespace causact {
namespace {

using SimTK::MobilizedBodyIndex;
using SimTK::Vec3;

// Ground plus bodies on Translation mobilizers (q = position of the body origin in W).
struct Scene {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};

  MobilizedBodyIndex add(const SimTK::DecorativeGeometry& g) {
    SimTK::Body::Rigid body(SimTK::MassProperties(1, Vec3(0), SimTK::UnitInertia(1)));
    body.addDecoration(SimTK::Transform(), g);
    SimTK::MobilizedBody::Translation mob(matter.Ground(), SimTK::Transform(), body,
                                          SimTK::Transform());
    return mob.getMobilizedBodyIndex();
  }
  SimTK::State init() { return system.realizeTopology(); }
  void place(SimTK::State& s, MobilizedBodyIndex b, const Vec3& p_W) {
    matter.getMobilizedBody(b).setQToFitTranslation(s, p_W);
    system.realize(s, SimTK::Stage::Position);
  }
};

// independent pinhole model: pixel coordinates (u right, v down; pixel k spans [k, k+1])
struct Pixel {
  double u, v;
};
Pixel projectPinhole(const Camera& c, const Vec3& p) {
  const Vec3 f = (c.target - c.eye).normalize();
  const Vec3 r = SimTK::cross(f, c.up).normalize();
  const Vec3 up = SimTK::cross(r, f);
  const Vec3 d = p - c.eye;
  const double focal = 0.5 * c.height / std::tan(0.5 * c.fovYDeg * SimTK::Pi / 180.0);
  return {0.5 * c.width + focal * SimTK::dot(d, r) / SimTK::dot(d, f),
          0.5 * c.height - focal * SimTK::dot(d, up) / SimTK::dot(d, f)};
}
Pixel toPixel(const Camera& c, const RetinalPercept& p) {
  return {(p.centroidX + 1) * 0.5 * c.width, (1 - p.centroidY) * 0.5 * c.height};
}
Vec3 cameraRight(const Camera& c) {
  return SimTK::cross((c.target - c.eye).normalize(), c.up).normalize();
}
Vec3 cameraUp(const Camera& c) {
  const Vec3 f = (c.target - c.eye).normalize();
  return SimTK::cross(SimTK::cross(f, c.up).normalize(), f);
}

class ProjectionTest : public ::testing::TestWithParam<int> {};

TEST_P(ProjectionTest, SmallSphereProjectsToPinholePixel) {
  Camera cam;
  cam.width = 160 * GetParam();
  cam.height = 120 * GetParam();
  Scene scene;
  const MobilizedBodyIndex ball = scene.add(SimTK::DecorativeSphere(0.01));
  SimTK::State s = scene.init();
  const Retina retina(cam);
  const std::vector<Vec3> points = {{0.35, 0.0, 0.05},  {0.25, 0.10, 0.0}, {0.45, -0.12, 0.10},
                                    {0.30, 0.15, 0.20}, {0.55, 0.05, -0.05}, {0.20, -0.20, 0.05}};
  for (const Vec3& p : points) {
    scene.place(s, ball, p);
    const RetinalPercept seen = retina.see(scene.system, s, {ball}, p);
    const Pixel expected = projectPinhole(cam, p);
    ASSERT_GT(expected.u, 5);
    ASSERT_LT(expected.u, cam.width - 5);
    ASSERT_GT(expected.v, 5);
    ASSERT_LT(expected.v, cam.height - 5);
    ASSERT_TRUE(seen.visible) << p;
    const Pixel got = toPixel(cam, seen);
    EXPECT_NEAR(got.u, expected.u, 1.0) << p;
    EXPECT_NEAR(got.v, expected.v, 1.0) << p;
    EXPECT_LE(std::abs(seen.centroidX), 1.0);
    EXPECT_LE(std::abs(seen.centroidY), 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Resolutions, ProjectionTest, ::testing::Values(1, 4));

TEST(Retina, CentroidMovesRightAndUpMonotonically) {
  const Camera cam;  // default 160 x 120 retina
  Scene scene;
  const MobilizedBodyIndex ball = scene.add(SimTK::DecorativeSphere(0.02));
  SimTK::State s = scene.init();
  const Retina retina(cam);
  struct Sweep {
    Vec3 dir;
    bool alongX;
  };
  const std::vector<Sweep> sweeps = {{cameraRight(cam), true},
                                     {Vec3(0, -1, 0), true},  // W -y is to the right here
                                     {cameraUp(cam), false}};
  for (const Sweep& sw : sweeps) {
    double previous = -2;
    for (int i = 0; i < 7; ++i) {
      const Vec3 p = cam.target + (-0.12 + 0.04 * i) * sw.dir;
      scene.place(s, ball, p);
      const RetinalPercept seen = retina.see(scene.system, s, {ball}, p);
      ASSERT_TRUE(seen.visible);
      const double c = sw.alongX ? seen.centroidX : seen.centroidY;
      EXPECT_GT(c, previous) << "step " << i << " dir " << sw.dir;
      previous = c;
    }
  }
}

TEST(Retina, DepthIsDistanceFromEyeToTarget) {
  const Camera cam;
  Scene scene;
  const MobilizedBodyIndex ball = scene.add(SimTK::DecorativeSphere(0.03));
  SimTK::State s = scene.init();
  const Retina retina(cam);
  for (const Vec3& p : {Vec3(0.35, 0, 0.05), Vec3(0.2, 0.1, 0.0), Vec3(0.5, -0.1, 0.15)}) {
    scene.place(s, ball, p);
    // the target point as the physics reports it after the motion
    const Vec3 p_W = scene.matter.getMobilizedBody(ball).getBodyOriginLocation(s);
    const RetinalPercept seen = retina.see(scene.system, s, {ball}, p_W);
    EXPECT_NEAR(seen.depth, (p - cam.eye).norm(), 1e-3);
    EXPECT_NEAR(seen.depth, (p_W - retina.eye().eye).norm(), 1e-12);
  }
}

TEST(Retina, OccluderHidesTargetAndRemovingItRestoresIt) {
  const Camera cam;
  Scene scene;
  const MobilizedBodyIndex ball = scene.add(SimTK::DecorativeSphere(0.03));
  const MobilizedBodyIndex wall = scene.add(SimTK::DecorativeBrick(Vec3(0.06)));
  SimTK::State s = scene.init();
  const Retina retina(cam);
  const Vec3 p = cam.target;
  scene.place(s, ball, p);
  scene.place(s, wall, cam.eye + 0.5 * (p - cam.eye));
  const RetinalPercept hidden = retina.see(scene.system, s, {ball}, p);
  EXPECT_FALSE(hidden.visible);
  EXPECT_EQ(hidden.pixelCount, 0);
  EXPECT_NEAR(hidden.depth, (p - cam.eye).norm(), 1e-9);  // depth comes from the physics

  // the occluder itself is visible when it is the target
  EXPECT_TRUE(retina.see(scene.system, s, {wall}, p).visible);

  // move the occluder behind the eye
  scene.place(s, wall, cam.eye - 1.0 * (p - cam.eye));
  const RetinalPercept shown = retina.see(scene.system, s, {ball}, p);
  EXPECT_TRUE(shown.visible);
  EXPECT_GT(shown.pixelCount, 20);
  EXPECT_NEAR(shown.centroidX, 0, 0.05);  // the target is on the optical axis
  EXPECT_NEAR(shown.centroidY, 0, 0.05);
}

TEST(Retina, OtherBodiesDoNotCountButTargetsAccumulate) {
  const Camera cam;
  Scene scene;
  const MobilizedBodyIndex a = scene.add(SimTK::DecorativeSphere(0.03));
  const MobilizedBodyIndex b = scene.add(SimTK::DecorativeSphere(0.03));
  SimTK::State s = scene.init();
  scene.place(s, a, cam.target);
  scene.place(s, b, cam.target + 0.15 * cameraRight(cam));
  const Retina retina(cam);
  const RetinalPercept onlyA = retina.see(scene.system, s, {a}, cam.target);
  const RetinalPercept onlyB = retina.see(scene.system, s, {b}, cam.target);
  const RetinalPercept both = retina.see(scene.system, s, {a, b}, cam.target);
  ASSERT_TRUE(onlyA.visible && onlyB.visible);
  EXPECT_NEAR(onlyA.centroidX, 0, 0.05);
  EXPECT_GT(onlyB.centroidX, onlyA.centroidX + 0.1);
  EXPECT_EQ(both.pixelCount, onlyA.pixelCount + onlyB.pixelCount);
  EXPECT_GT(both.centroidX, onlyA.centroidX);
  EXPECT_LT(both.centroidX, onlyB.centroidX);
}

TEST(Retina, ThreadsSeeWhatTheMainThreadSees) {
  const Camera cam;
  Scene scene;
  const MobilizedBodyIndex ball = scene.add(SimTK::DecorativeSphere(0.03));
  SimTK::State s = scene.init();
  const Vec3 p(0.3, 0.05, 0.1);
  scene.place(s, ball, p);
  const Retina retina(cam);
  const RetinalPercept ref = retina.see(scene.system, s, {ball}, p);
  std::vector<RetinalPercept> got(2);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      const SimTK::State mine = s;  // one State per thread
      for (int k = 0; k < 5; ++k) got[t] = retina.see(scene.system, mine, {ball}, p);
    });
  }
  for (auto& th : threads) th.join();
  for (const RetinalPercept& g : got) {
    EXPECT_EQ(g.pixelCount, ref.pixelCount);
    EXPECT_DOUBLE_EQ(g.centroidX, ref.centroidX);
    EXPECT_DOUBLE_EQ(g.centroidY, ref.centroidY);
  }
}

}  // namespace
}  // namespace causact
