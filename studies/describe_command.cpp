#include "studies/describe_command.h"

#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>

#include "biomech/retina/camera.h"
#include "biomech/workspace.h"
#include "control/world.h"
#include "studies/model_description.h"

namespace causact {

void addDescribeCommand(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("describe", "Print the model: arm, hand, taxels, objects, eye");
  cmd->add_flag("--json", *json, "Print JSON instead of text");
  cmd->callback([json] {
    const auto model = describeModel(WorldParameters{}, Camera{}, TableWorkspace{});
    std::cout << (*json ? model.dump(2) + "\n" : formatModel(model));
  });
}

}  // namespace causact
