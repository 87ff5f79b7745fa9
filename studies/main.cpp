// causact: the command line. Subcommands are thin; the work lives in the libraries.
#include <iostream>

#include <CLI/CLI.hpp>

#include "biomech/retina/camera.h"
#include "causact/version.h"
#include "studies/cli_errors.h"
#include "studies/model_description.h"
#include "studies/scene_command.h"

namespace {

using namespace causact;

int run(int argc, char** argv) {
  CLI::App app{"causact: effect-based motor learning on a simulated arm and tactile hand "
               "(Lee-Hand & Knott 2015)"};
  app.set_version_flag("--version", std::string(kVersion));
  app.require_subcommand(1);

  bool describeJson = false;
  CLI::App* describe = app.add_subcommand("describe", "Print the model: arm, hand, taxels, objects, eye");
  describe->add_flag("--json", describeJson, "Print JSON instead of text");

  SceneRequest scene;
  std::string at, arm, size;
  CLI::App* sceneCmd =
      app.add_subcommand("scene", "Render a lit, shaded picture of the arm, hand and object to PNG");
  sceneCmd->add_option("--out", scene.out, "PNG file to write (a .json sidecar is written beside it)")
      ->required();
  sceneCmd->add_option("--object", scene.object, "cylinder, lever, door, plates or none")
      ->capture_default_str();
  sceneCmd->add_option("--at", at, "Object location X,Y on the table [m] (default 0.35,0)");
  sceneCmd->add_option("--view", scene.view, "eye (the retina's viewpoint) or side")
      ->capture_default_str();
  sceneCmd->add_option("--arm", arm, "Arm angles Q1,Q2,Q3 [rad] (default: rest posture)");
  sceneCmd->add_option("--size", size, "Image size W,H [px] (default 800,600)");
  sceneCmd->add_flag("--overwrite", scene.overwrite, "Replace an existing output file");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  try {
    if (*describe) {
      const auto model = describeModel(WorldParameters{}, Camera{}, TableWorkspace{});
      std::cout << (describeJson ? model.dump(2) + "\n" : formatModel(model));
      return kExitOk;
    }
    if (*sceneCmd) {
      if (!at.empty()) {
        const auto v = parseNumberList(at, 2, "--at");
        scene.x = v[0];
        scene.y = v[1];
      }
      if (!arm.empty()) {
        const auto v = parseNumberList(arm, 3, "--arm");
        scene.arm = ArmAngles{v[0], v[1], v[2]};
      }
      if (!size.empty()) {
        const auto v = parseNumberList(size, 2, "--size");
        scene.width = static_cast<int>(v[0]);
        scene.height = static_cast<int>(v[1]);
      }
      runScene(scene);
      std::cout << "wrote " << scene.out << "\n";
      return kExitOk;
    }
  } catch (const BadInput& e) {
    std::cerr << "causact: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "causact: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
