// The simulated retina of Lee-Hand & Knott 2015, section 2.3.1.
#pragma once

#include <Simbody.h>

#include <utility>
#include <vector>

#include "biomech/retina/camera.h"

namespace causact {

/// What the retina reports about a target (paper 2.3.1): two dimensions from the centroid of
/// the target's projection on the retina, the third (depth) read directly from the physics.
struct RetinalPercept {
  double centroidX = 0;  ///< centroid, image right, in [-1, 1]: (u - W/2) / (W/2); 0 if not visible
  double centroidY = 0;  ///< centroid, image up, in [-1, 1]: (H/2 - v) / (H/2); 0 if not visible
  double depth = 0;      ///< |p_target - eye| [m], from the physics engine (even if occluded)
  int pixelCount = 0;    ///< number of retinal pixels showing the target
  bool visible = false;  ///< pixelCount > 0
};

/// A fixed eye (pinhole camera) that renders a visibility mask of the target bodies with
/// OffscreenRenderer and reduces it to a centroid. The retina's resolution is the Camera's
/// width x height (default 160 x 120). Thread-safe: each thread uses its own GL context.
class Retina {
 public:
  explicit Retina(Camera eye) : eye_(std::move(eye)) {}

  /// Looks at the target: centroid (sub-pixel: mean of covered pixel centres) of the
  /// visible parts of `targetBodies`' geometry, depth = |targetPoint_W - eye| [m].
  /// `state` should be realized to Stage::Position.
  RetinalPercept see(const SimTK::MultibodySystem& system, const SimTK::State& state,
                     const std::vector<SimTK::MobilizedBodyIndex>& targetBodies,
                     const SimTK::Vec3& targetPoint_W) const;

  const Camera& eye() const { return eye_; }

 private:
  Camera eye_;
};

}  // namespace causact
