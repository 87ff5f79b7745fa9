#include "studies/map_command.h"

#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "studies/cli_errors.h"
#include "studies/cli_options.h"
#include "studies/output_files.h"
#include "studies/perturbation_map.h"
#include "studies/staged_directory.h"

namespace causact {

namespace {

/// The command line's view of a map: the spec, and what CLI11 parses into lists first.
struct MapArguments {
  PerturbationMapSpec spec;
  std::vector<double> at{0.35, 0.0};
  std::vector<double> goal;
  std::string out;
};

void runMapCommand(MapArguments& a) {
  PerturbationMapSpec& map = a.spec;
  map.base.at = {a.at[0], a.at[1]};
  map.base.schedule.goal = {a.goal[0], a.goal[1], a.goal[2]};
  try {
    validatePerturbationMapSpec(map);
  } catch (const std::invalid_argument& e) {
    throw asFlagError(e);
  }
  StagedDirectory out(a.out);  // checked and made before the trials run
  const auto cells = runPerturbationMap(map);
  const auto summary = writePerturbationMap(out.path().string(), map, cells);
  out.commit();
  std::cout << cells.size() << " perturbations:";
  for (const auto& [label, v] : summary["outcomes"].items())
    std::cout << " " << label << " " << v["count"].get<int>();
  std::cout << "\nwrote " << a.out << "/map.csv and map.json\n";
}

}  // namespace

void addMapCommand(CLI::App& app) {
  auto a = std::make_shared<MapArguments>();
  PerturbationMapSpec& map = a->spec;
  map.values = {-0.75, -0.5, -0.25, 0, 0.25, 0.5, 0.75};
  CLI::App* cmd = app.add_subcommand(
      "map", "Run one trial per perturbation on a grid around a goal; write map.csv and map.json");
  addObjectChoice(*cmd, "--object", map.base.object);
  addNumberList(*cmd, "--at", a->at, 2, "Object location X,Y on the table [m]")
      ->capture_default_str();
  addNumberList(*cmd, "--goal", a->goal, 3, "Goal arm angles Q1,Q2,Q3 [rad]")->required();
  addNumberList(*cmd, "--values", map.values, 0,
                "Values of each perturbation component [rad]; the grid is their cube")
      ->capture_default_str();
  cmd->add_option("--duration", map.base.duration, "Trial length [s]")->capture_default_str();
  cmd->add_option("--removal-distance", map.base.schedule.removalDistance,
                  "Hand-to-target distance d that removes the perturbation [m]")
      ->capture_default_str();
  cmd->add_option("--threads", map.threads, "Trials run at once (results do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--out", a->out, "Directory to create (must not hold files)")->required();
  cmd->callback([a] { runMapCommand(*a); });
}

}  // namespace causact
