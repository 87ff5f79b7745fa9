// A pinhole camera looking into the world, frame W.
#pragma once

#include <Simbody.h>

#include <cmath>

namespace causact {

/// Pinhole camera: position, aim and field of view; frame W [m].
///
/// The defaults are the agent's eye: on the front of the head, left of and
/// above the (right) shoulder, looking down at the middle of the workspace.
struct Camera {
  SimTK::Vec3 eye{0.01, 0.16, 0.62};     ///< optical centre in W [m]
  SimTK::Vec3 target{0.36, -0.02, 0.0};  ///< point the optical axis passes through, W [m]
  SimTK::Vec3 up{0.0, 0.0, 1.0};         ///< approximate up direction, W
  double fovYDeg = 62.0;                 ///< vertical field of view [deg]
  int width = 160;                      ///< image width [px]
  int height = 120;                     ///< image height [px]
};

/// Orthonormal camera axes in W: image right, image up, and forward (optical axis).
struct CameraAxes {
  SimTK::Vec3 right_W;
  SimTK::Vec3 up_W;
  SimTK::Vec3 forward_W;
};

/// Camera axes from eye, target and the approximate up (Gram-Schmidt).
/// If `up` is (nearly) parallel to the optical axis, W's y or x axis is used instead.
inline CameraAxes calcCameraAxes(const Camera& cam) {
  SimTK::Vec3 f = cam.target - cam.eye;
  const double fn = f.norm();
  f = fn > 0 ? f / fn : SimTK::Vec3(1, 0, 0);
  SimTK::Vec3 upHint = cam.up;
  if (upHint.norm() == 0 || SimTK::cross(f, upHint).norm() < 1e-9 * upHint.norm()) {
    upHint = std::abs(f[1]) < 0.9 ? SimTK::Vec3(0, 1, 0) : SimTK::Vec3(1, 0, 0);
  }
  SimTK::Vec3 r = SimTK::cross(f, upHint);
  r /= r.norm();
  const SimTK::Vec3 u = SimTK::cross(r, f);
  return {r, u, f};
}

/// Focal length in pixels for the vertical field of view: f = (H/2) / tan(fovY/2) [px].
inline double calcFocalLengthPx(const Camera& cam) {
  return 0.5 * cam.height / std::tan(0.5 * cam.fovYDeg * SimTK::Pi / 180.0);
}

}  // namespace causact
