// `causact scene`: a lit, shaded picture of the world (paper Figures 1–2).
#pragma once

#include <optional>
#include <string>

#include "biomech/arm_parameters.h"

namespace CLI {
class App;
}

namespace causact {

/// What to draw and where to write it.
struct SceneRequest {
  std::string out;                  ///< PNG path; must not exist unless `overwrite`
  std::string object = "cylinder";  ///< an object name, or "none"
  double x = 0.35;                  ///< object placement, W x [m]
  double y = 0.0;                   ///< object placement, W y [m]
  std::string view = "eye";         ///< "eye" (the retina's viewpoint), "side" or "top"
  int width = 800;                  ///< [px]
  int height = 600;                 ///< [px]
  std::optional<ArmAngles> arm;     ///< arm posture [rad]; rest posture if absent
  /// A `causact trial` output directory: draw its object at its placement, and the arm and
  /// hand as recorded at `time` (the last sample if absent); then object, x, y, arm are unused.
  std::string trial;
  std::optional<double> time;       ///< [s]
  bool overwrite = false;
};

/// Validates the request, renders and writes the PNG plus a JSON sidecar
/// (`<out>.json`: parameters and version). A recorded trial's articulated object is
/// drawn at rest (the record holds its displacement, not its pose); the sidecar then
/// says so and gives the displacement.
/// @throws BadInput naming the offending argument; nothing is written then.
void runScene(const SceneRequest& request);

/// Registers `scene` on `app`: its options, and a callback that runs it.
void addSceneCommand(CLI::App& app);

}  // namespace causact
