// The retina looking at the real world: table, arm at rest, and each target object.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "biomech/retina/camera.h"
#include "biomech/retina/retina.h"
#include "biomech/workspace.h"
#include "control/world.h"
#include "objects/object_catalog.h"

namespace causact {
namespace {

using SimTK::Vec3;

struct Look {
  RetinalPercept percept;
  Vec3 reference;           // object's reference point, W
  int pixelsArmAway = 0;    // target pixels with the arm swung up out of the way
};

/// Builds the world with `object` at (x, y), arm at rest, and looks at the object.
Look look(const std::string& object, double x, double y, bool alsoArmAway = false) {
  World world(WorldParameters{}, makeObject(object), TablePlacement{x, y});
  SimTK::State s = world.restState();
  world.system().realize(s, SimTK::Stage::Position);
  const Retina retina{Camera{}};
  Look out;
  out.reference = world.object()->referencePoint(s);
  out.percept = retina.see(world.system(), s, world.object()->bodies(), out.reference);
  if (alsoArmAway) {
    // the arm moved out of the way (straight up; raised high to the left): the most target
    // pixels seen in either pose is what the eye would see without the arm
    for (const ArmAngles& away : {ArmAngles{0.0, -0.5 * SimTK::Pi, 0.0}, ArmAngles{1.4, -1.3, 0.0}}) {
      world.body().setArmAngles(s, away);
      world.system().realize(s, SimTK::Stage::Position);
      out.pixelsArmAway = std::max(
          out.pixelsArmAway,
          retina.see(world.system(), s, world.object()->bodies(), out.reference).pixelCount);
    }
  }
  return out;
}

bool insideImage(const RetinalPercept& p) {
  return p.centroidX > -1.0 && p.centroidX < 1.0 && p.centroidY > -1.0 && p.centroidY < 1.0;
}

TEST(RetinaWorldTest, CameraRightIsMostlyMinusWorldY) {
  // the −y sweep below relies on this: image right is horizontal and mostly W −y
  const CameraAxes axes = calcCameraAxes(Camera{});
  EXPECT_GT(-axes.right_W[1], std::abs(axes.right_W[0]));
  EXPECT_NEAR(axes.right_W[2], 0.0, 1e-12);
}

TEST(RetinaWorldTest, CylinderMovedAlongCameraRightMovesCentroidRight) {
  // placements through the workspace centre along the horizontal image-right direction
  const TableWorkspace ws;
  const CameraAxes axes = calcCameraAxes(Camera{});
  const Vec3 right(axes.right_W[0], axes.right_W[1], 0.0);
  const Vec3 dir = right / right.norm();
  double previous = -2.0;
  int placements = 0;
  for (double s = -0.15; s <= 0.15 + 1e-9; s += 0.05) {
    const double x = 0.35 + s * dir[0], y = 0.0 + s * dir[1];
    if (!ws.contains(x, y)) continue;
    SCOPED_TRACE("(" + std::to_string(x) + ", " + std::to_string(y) + ")");
    const Look l = look("cylinder", x, y);
    ASSERT_TRUE(l.percept.visible);
    EXPECT_TRUE(insideImage(l.percept));
    EXPECT_GT(l.percept.centroidX, previous);
    previous = l.percept.centroidX;
    ++placements;
  }
  EXPECT_GE(placements, 5);
}

TEST(RetinaWorldTest, CylinderMovedRightMovesCentroidRight) {
  const TableWorkspace ws;
  const CameraAxes axes = calcCameraAxes(Camera{});
  ASSERT_GT(SimTK::dot(axes.right_W, Vec3(0, -1, 0)), 0.0);
  for (double x : {0.30, 0.35, 0.45}) {
    SCOPED_TRACE("x = " + std::to_string(x));
    std::vector<double> ys;
    for (double y = 0.25; y >= -0.2 - 1e-9; y -= 0.075) ys.push_back(y);  // 7 placements, −y
    double previous = -2.0;
    int placements = 0;
    for (double y : ys) {
      if (!ws.contains(x, y)) continue;  // (0.45, 0.25) lies beyond maxRadius
      SCOPED_TRACE("y = " + std::to_string(y));
      const Look l = look("cylinder", x, y);
      ASSERT_TRUE(l.percept.visible);
      EXPECT_TRUE(insideImage(l.percept));
      EXPECT_GT(l.percept.centroidX, previous);
      previous = l.percept.centroidX;
      ++placements;
    }
    EXPECT_GE(placements, 5);
  }
}

TEST(RetinaWorldTest, CylinderVisibleAtWorkspaceCornersWithArmAtRest) {
  const TableWorkspace ws;
  for (double r : {ws.minRadius, ws.maxRadius}) {
    for (double a : {ws.minAzimuth, ws.maxAzimuth}) {
      const double x = r * std::cos(a), y = r * std::sin(a);
      SCOPED_TRACE("corner r = " + std::to_string(r) + ", azimuth = " + std::to_string(a) +
                   " -> (" + std::to_string(x) + ", " + std::to_string(y) + ")");
      ASSERT_TRUE(ws.contains(x * (1 - 1e-9), y * (1 - 1e-9)) || ws.contains(x, y));
      const Look l = look("cylinder", x, y, /*alsoArmAway=*/true);
      EXPECT_TRUE(l.percept.visible);
      EXPECT_TRUE(insideImage(l.percept));
      // how much of the cylinder the resting arm hides: none (ArmParameters::rest is "out of
      // the eye's view of the workspace")
      const double shown =
          l.pixelsArmAway > 0 ? double(l.percept.pixelCount) / l.pixelsArmAway : 0.0;
      std::printf("corner (%.3f, %.3f): %d px at rest, %d px arm away (%.0f %% shown)\n", x, y,
                  l.percept.pixelCount, l.pixelsArmAway, 100 * shown);
      EXPECT_GT(l.pixelsArmAway, 0);
      EXPECT_EQ(l.percept.pixelCount, l.pixelsArmAway) << "the resting arm occludes the target";
    }
  }
}

TEST(RetinaWorldTest, DepthIsDistanceFromEyeToReferencePoint) {
  const Vec3 eye = Camera{}.eye;
  for (const auto& xy : std::vector<std::pair<double, double>>{
           {0.25, 0.2}, {0.35, 0.0}, {0.45, -0.15}, {0.30, -0.2}, {0.40, 0.15}}) {
    SCOPED_TRACE(std::to_string(xy.first) + ", " + std::to_string(xy.second));
    const Look l = look("cylinder", xy.first, xy.second);
    EXPECT_NEAR(l.percept.depth, (l.reference - eye).norm(), 1e-3);
    // the reference point stands for the object at its placement
    EXPECT_NEAR(l.reference[0], xy.first, 0.05);
    EXPECT_NEAR(l.reference[1], xy.second, 0.05);
  }
}

TEST(RetinaWorldTest, EveryObjectVisibleAtCentralPlacement) {
  const Vec3 eye = Camera{}.eye;
  for (const char* name : {"cylinder", "lever", "door", "plates"}) {
    SCOPED_TRACE(name);
    const Look l = look(name, 0.35, 0.0, /*alsoArmAway=*/true);
    EXPECT_TRUE(l.percept.visible);
    EXPECT_GT(l.percept.pixelCount, 0);
    EXPECT_TRUE(insideImage(l.percept))
        << l.percept.centroidX << ", " << l.percept.centroidY;
    EXPECT_NEAR(l.percept.depth, (l.reference - eye).norm(), 1e-3);
    EXPECT_EQ(l.percept.pixelCount, l.pixelsArmAway) << "the resting arm occludes the target";
    std::printf("%s at (0.35, 0): centroid (%.3f, %.3f), %d px at rest, %d px arm away\n",
                name, l.percept.centroidX, l.percept.centroidY, l.percept.pixelCount,
                l.pixelsArmAway);
  }
}

}  // namespace
}  // namespace causact
