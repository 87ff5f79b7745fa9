#include "studies/scene_command.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "biomech/retina/offscreen_renderer.h"
#include "biomech/retina/png_writer.h"
#include "biomech/workspace.h"
#include "causact/version.h"
#include "control/world.h"
#include "objects/object_catalog.h"
#include "studies/cli_errors.h"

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
  const auto names = objectNames();
  if (r.object != "none" && std::find(names.begin(), names.end(), r.object) == names.end()) {
    std::string valid;
    for (const auto& n : names) valid += n + ", ";
    throw BadInput("--object: unknown object '" + r.object + "' (valid: " + valid + "none)");
  }
  const TableWorkspace ws;
  if (!ws.contains(r.x, r.y))
    throw BadInput("--at: location (" + std::to_string(r.x) + ", " + std::to_string(r.y) +
                   ") is out of reach; the reachable table region is " + ws.describe());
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
  const std::string tmpJson = r.out + ".json.partial";
  std::ofstream(tmpJson) << sidecar.dump(2) << "\n";
  fs::rename(tmpPng, r.out);
  fs::rename(tmpJson, r.out + ".json");
}

}  // namespace causact
