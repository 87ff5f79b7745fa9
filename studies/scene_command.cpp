#include "studies/scene_command.h"

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "studies/cli_errors.h"
#include "studies/cli_options.h"
#include "studies/output_files.h"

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
#include "studies/trial_frame.h"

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

/// A camera above the object looking straight down, image up = forward (W +x): the
/// hand around the object.
Camera topCamera(double x, double y) {
  Camera c;
  c.eye = SimTK::Vec3(x, y, 0.85);
  c.target = SimTK::Vec3(x, y, 0.07);
  c.up = SimTK::Vec3(1, 0, 0);
  c.fovYDeg = 30.0;
  return c;
}

void validate(const SceneRequest& r) {
  try {
    validateObjectName(r.object);
    validatePlacement({r.x, r.y});
  } catch (const std::invalid_argument& e) {
    throw BadInput(std::string("--") + e.what());
  }
  if (r.view != "eye" && r.view != "side" && r.view != "top")
    throw BadInput("--view: expected 'eye', 'side' or 'top', got '" + r.view + "'");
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
  requireNewFile(r.out, ".png", r.overwrite);
  if (!r.overwrite && fs::exists(r.out + ".json"))
    throw BadInput("--out: '" + r.out + ".json' (the sidecar) exists; pass --overwrite to replace it");
}

}  // namespace

void runScene(const SceneRequest& request) {
  SceneRequest r = request;
  WorldParameters params;
  std::optional<TrialFrame> frame;
  if (!r.trial.empty()) {
    if (r.arm) throw BadInput("--arm: a --trial picture takes the posture from the record");
    frame = readTrialFrame(r.trial, r.time, params.hand);
    r.object = frame->object;
    r.x = frame->x;
    r.y = frame->y;
  } else if (r.time) {
    throw BadInput("--time: needs --trial");
  }
  validate(r);
  World world(params, r.object == "none" ? nullptr : makeObject(r.object), {r.x, r.y});
  SimTK::State state = world.restState();
  if (frame) {
    world.body().setArmAngles(state, frame->arm);
    try {
      world.body().setHandAngles(state, frame->hand);
    } catch (const std::invalid_argument& e) {
      throw BadInput(std::string("--trial: ") + e.what());
    }
    if (world.object()) world.object()->setCoordinate(state, frame->objectCoordinate);
  } else if (r.arm) {
    world.body().setArmAngles(state, *r.arm);
  }
  world.system().realize(state, SimTK::Stage::Position);

  Camera camera = r.view == "eye"    ? Camera{}
                  : r.view == "side" ? sideCamera()
                                     : topCamera(r.x, r.y);
  camera.width = r.width;
  camera.height = r.height;
  OffscreenRenderer renderer;
  const RgbImage image = renderer.render(world.system(), state, camera);

  // write next to the target, then rename: a failure leaves nothing behind
  const std::string tmpPng = r.out + ".partial";
  writePng(tmpPng, image);
  const ArmAngles q = world.body().armAngles(state);
  nlohmann::json sidecar = {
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
  if (frame) {
    sidecar["trial"] = r.trial;
    sidecar["time_s"] = frame->t;
    sidecar["hand_rad"] = frame->hand;
    sidecar["object_displacement"] = frame->objectDisplacement;
    // read back from the posed state: what the picture shows
    sidecar["object_q"] = world.object() ? world.object()->coordinate(state) : 0.0;
  }
  writeFileAtomically(r.out + ".json", sidecar.dump(2) + "\n");
  fs::rename(tmpPng, r.out);
}

void addSceneCommand(CLI::App& app) {
  auto r = std::make_shared<SceneRequest>();
  auto at = std::make_shared<std::vector<double>>();
  auto arm = std::make_shared<std::vector<double>>();
  auto size = std::make_shared<std::vector<int>>();
  CLI::App* cmd =
      app.add_subcommand("scene", "Render a lit, shaded picture of the arm, hand and object to PNG");
  cmd->add_option("--out", r->out, "PNG file to write (a .json sidecar is written beside it)")
      ->required();
  addObjectChoice(*cmd, "--object", r->object);
  addNumberList(*cmd, "--at", *at, 2, "Object location X,Y on the table [m] (default 0.35,0)");
  cmd->add_option("--view", r->view, "eye (the retina's viewpoint), side, or top (above the object)")
      ->check(CLI::IsMember({"eye", "side", "top"}))
      ->capture_default_str();
  addNumberList(*cmd, "--arm", *arm, 3, "Arm angles Q1,Q2,Q3 [rad] (default: rest posture)");
  cmd->add_option("--size", *size, "Image size W,H [px] (default 800,600)")
      ->delimiter(',')
      ->expected(2);
  cmd->add_option("--trial", r->trial,
                  "Directory written by `causact trial`: draw its object, arm and hand as recorded");
  cmd->add_option("--time", r->time, "With --trial: time of the sample to draw [s] (default: the last)");
  cmd->add_flag("--overwrite", r->overwrite, "Replace an existing output file");
  cmd->callback([cmd, r, at, arm, size] {
    if (!r->trial.empty() && (cmd->count("--object") > 0 || !at->empty()))
      throw BadInput("--trial: the object and its placement come from the record; drop --object and --at");
    if (!at->empty()) {
      r->x = (*at)[0];
      r->y = (*at)[1];
    }
    if (!arm->empty()) r->arm = ArmAngles{(*arm)[0], (*arm)[1], (*arm)[2]};
    if (!size->empty()) {
      r->width = (*size)[0];
      r->height = (*size)[1];
    }
    runScene(*r);
    std::cout << "wrote " << r->out << "\n";
  });
}

}  // namespace causact
