#include "studies/scene_command.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "biomech/retina/offscreen_renderer.h"
#include "biomech/retina/png_writer.h"
#include "causact/version.h"
#include "control/trial.h"
#include "control/world.h"
#include "objects/object_catalog.h"
#include "studies/cli_errors.h"
#include "studies/output_files.h"

namespace causact {

namespace fs = std::filesystem;

namespace {

/// A camera to the right of the table looking left at the workspace.
Camera sideCamera() {
  Camera c;
  c.eye = SimTK::Vec3(0.42, -1.10, 0.50);
  c.target = SimTK::Vec3(0.28, 0.0, 0.24);
  c.fovYDeg = 40.0;
  return c;
}

void validate(const SceneRequest& r) {
  try {
    validateObjectName(r.object);
    validatePlacement({r.x, r.y});
  } catch (const std::invalid_argument& e) {
    throw BadInput(std::string("--") + e.what());
  }
  if (r.view != "eye" && r.view != "side")
    throw BadInput("--view: expected 'eye' or 'side', got '" + r.view + "'");
  if (r.width < 16 || r.width > 4096 || r.height < 16 || r.height > 4096)
    throw BadInput("--size: width and height must lie in [16, 4096] px");
  if (r.arm) {
    const ArmParameters arm;
    for (int j = 0; j < 3; ++j)
      if ((*r.arm)[j] < arm.range[j].low || (*r.arm)[j] > arm.range[j].high)
        throw BadInput("--arm: angle " + std::to_string(j + 1) + " = " +
                       std::to_string((*r.arm)[j]) + " rad is outside the joint range [" +
                       std::to_string(arm.range[j].low) + ", " + std::to_string(arm.range[j].high) +
                       "]");
  }
  if (r.out.empty()) throw BadInput("--out: a PNG path is required");
  const fs::path out(r.out);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(dir))
    throw BadInput("--out: directory '" + dir.string() + "' does not exist");
  if (!r.overwrite && (fs::exists(out) || fs::exists(r.out + ".json")))
    throw BadInput("--out: '" + r.out + "' (or its .json sidecar) exists; pass --overwrite to replace it");
}

}  // namespace

void runScene(const SceneRequest& r) {
  validate(r);
  WorldParameters params;
  World world(params, r.object == "none" ? nullptr : makeObject(r.object), {r.x, r.y});
  SimTK::State state = world.restState();
  if (r.arm) world.body().setArmAngles(state, *r.arm);
  world.system().realize(state, SimTK::Stage::Position);

  Camera camera = r.view == "eye" ? Camera{} : sideCamera();
  camera.width = r.width;
  camera.height = r.height;
  OffscreenRenderer renderer;
  const RgbImage image = renderer.render(world.system(), state, camera);

  // write next to the target, then rename: a failure leaves nothing behind
  const std::string tmpPng = r.out + ".partial";
  writePng(tmpPng, image);
  const ArmAngles q = world.body().armAngles(state);
  const nlohmann::json sidecar = {
      {"version", kVersion},
      {"command", "scene"},
      {"object", r.object},
      {"at_m", {r.x, r.y}},
      {"view", r.view},
      {"size_px", {r.width, r.height}},
      {"arm_rad", {q[0], q[1], q[2]}},
      {"camera", {{"eye", {camera.eye[0], camera.eye[1], camera.eye[2]}},
                  {"target", {camera.target[0], camera.target[1], camera.target[2]}},
                  {"fov_y_deg", camera.fovYDeg}}},
  };
  writeFileAtomically(r.out + ".json", sidecar.dump(2) + "\n");
  fs::rename(tmpPng, r.out);
}

}  // namespace causact
