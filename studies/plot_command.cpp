#include "studies/plot_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "biomech/hand_parameters.h"
#include "studies/cli_errors.h"
#include "studies/output_files.h"
#include "studies/plot_scripts.h"
#include "studies/trial_frame.h"

namespace causact {

namespace fs = std::filesystem;

namespace {

struct PlotTrialRequest {
  std::string trial;  ///< a `causact trial` directory
  std::string out;    ///< PNG to write
  bool overwrite = false;
};

/// Refuses a trial directory the figure cannot be drawn from, before anything is written.
void requirePlottableTrial(const std::string& dir) {
  readTrialFrame(dir, std::nullopt, HandParameters{});  // files, columns, numbers
  const fs::path json = fs::path(dir) / "trial.json";
  nlohmann::json t;
  try {
    std::ifstream(json) >> t;
  } catch (const std::exception& e) {
    throw BadInput("--trial: " + json.string() + ": " + e.what());
  }
  for (const char* key : {"spec", "outcome", "model"})
    if (!t.contains(key) || !t[key].is_object())
      throw BadInput("--trial: " + json.string() + " has no '" + key + "' record");
  if (!t["spec"].contains("perturbations_rad") || !t["model"].contains("objects"))
    throw BadInput("--trial: " + json.string() + " lacks spec.perturbations_rad or model.objects");
}

}  // namespace

void plotTrial(const std::string& trial, const std::string& png, bool overwrite) {
  requirePlottableTrial(trial);
  requireNewFile(png, ".png", overwrite);
  drawFigureAtomically("plot_trial.py", {trial}, png);
}

void addPlotCommand(CLI::App& app) {
  CLI::App* plot = app.add_subcommand("plot", "Figures of recorded runs: trial");
  plot->require_subcommand(1);
  auto r = std::make_shared<PlotTrialRequest>();
  CLI::App* cmd = plot->add_subcommand(
      "trial",
      "Dynamics figure of a recorded trial: angles vs goal and set-point, velocities, torque "
      "terms, hand path and speed, skin forces, the object's coordinate");
  cmd->add_option("trial", r->trial, "Directory written by `causact trial`")->required();
  cmd->add_option("--out", r->out, "PNG file to write")->required();
  cmd->add_flag("--overwrite", r->overwrite, "Replace an existing output file");
  cmd->callback([r] {
    plotTrial(r->trial, r->out, r->overwrite);
    std::cout << "wrote " << r->out << "\n";
  });
}

}  // namespace causact
