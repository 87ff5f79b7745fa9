#include "studies/filmstrip_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "biomech/hand_parameters.h"
#include "studies/cli_errors.h"
#include "studies/cli_options.h"
#include "studies/output_files.h"
#include "studies/plot_scripts.h"
#include "studies/scene_command.h"
#include "studies/trial_frame.h"

namespace causact {

namespace fs = std::filesystem;

void runFilmstrip(const FilmstripRequest& r) {
  if (r.frames < 2 || r.frames > 24) throw BadInput("--frames: must lie in [2, 24]");
  if (r.size.size() != 2 || r.size[0] < 16 || r.size[1] < 16 || r.size[0] > 2048 ||
      r.size[1] > 2048)
    throw BadInput("--size: W,H each in [16, 2048] px");
  const TrialFrame last = readTrialFrame(r.trial, std::nullopt, HandParameters{});  // checks
  nlohmann::json record;
  std::ifstream(fs::path(r.trial) / "trial.json") >> record;
  requireNewFile(r.out, ".png", r.overwrite);
  const fs::path out(r.out);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  // frames rendered into a scratch folder beside the output, removed at the end
  const fs::path scratch = dir / (out.stem().string() + ".frames.partial");
  std::error_code ignored;
  fs::remove_all(scratch, ignored);
  fs::create_directories(scratch);
  nlohmann::json frames = nlohmann::json::array();
  try {
    for (int k = 0; k < r.frames; ++k) {
      SceneRequest scene;
      scene.trial = r.trial;
      scene.time = last.t * k / (r.frames - 1);
      scene.view = r.view;
      scene.width = r.size[0];
      scene.height = r.size[1];
      scene.out = (scratch / ("frame" + std::to_string(k) + ".png")).string();
      runScene(scene);
      frames.push_back({{"png", scene.out}, {"t_s", *scene.time}});
    }
    std::ostringstream title;
    const auto& at = record["spec"]["at_m"];
    title << record["spec"]["object"].get<std::string>() << " at (" << at[0].get<double>() << ", "
          << at[1].get<double>() << ") m: tactile "
          << record["outcome"]["tactile"]["class"].get<std::string>() << ", event "
          << (record["outcome"]["event"]["event"].is_string()
                  ? record["outcome"]["event"]["event"].get<std::string>()
                  : std::string("none"));
    const fs::path list = scratch / "frames.json";
    std::ofstream(list) << nlohmann::json{{"title", title.str()}, {"frames", frames}}.dump(2);
    drawFigureAtomically("filmstrip.py", {list.string()}, out);
  } catch (...) {
    fs::remove_all(scratch, ignored);
    throw;
  }
  fs::remove_all(scratch, ignored);
}

void addFilmstripCommand(CLI::App& app) {
  auto r = std::make_shared<FilmstripRequest>();
  CLI::App* cmd = app.add_subcommand(
      "filmstrip", "Render N instants of a recorded trial, tiled with their times (Figure 8)");
  cmd->add_option("--trial", r->trial, "Directory written by `causact trial`")->required();
  cmd->add_option("--frames", r->frames, "Frames, evenly spaced from the first to the last sample")
      ->capture_default_str()
      ->check(CLI::Range(2, 24));
  cmd->add_option("--out", r->out, "PNG file to write")->required();
  cmd->add_option("--view", r->view, "side, top (above the object) or eye (the retina's)")
      ->check(CLI::IsMember({"side", "top", "eye"}))
      ->capture_default_str();
  cmd->add_option("--size", r->size, "Size of each frame W,H [px]")
      ->delimiter(',')
      ->expected(2)
      ->check(CLI::Range(16, 2048));
  cmd->add_flag("--overwrite", r->overwrite, "Replace an existing output file");
  cmd->callback([r] {
    runFilmstrip(*r);
    std::cout << "wrote " << r->out << " (" << r->frames << " frames)\n";
  });
}

}  // namespace causact
