// `causact filmstrip --trial DIR --frames N --out FILE.png`: N instants of a recorded trial
// rendered offscreen (scene_command.h) and tiled with their times (the paper's Figure 8).
#pragma once

namespace CLI {
class App;
}

#include <string>
#include <vector>

namespace causact {

/// What to render.
struct FilmstripRequest {
  std::string trial;                ///< a `causact trial` directory
  int frames = 6;                   ///< evenly spaced from the first to the last sample
  std::string out;                  ///< PNG to write
  std::string view = "side";        ///< side, top or eye
  std::vector<int> size{400, 300};  ///< each frame W, H [px]
  bool overwrite = false;
};

/// Renders the frames into a scratch folder beside `out`, tiles them and removes the folder;
/// `out` appears only when complete.
/// @throws BadInput if the trial directory is missing or malformed or `out` exists (and not
/// `overwrite`).
void runFilmstrip(const FilmstripRequest& request);

/// Registers `filmstrip` on `app`.
void addFilmstripCommand(CLI::App& app);

}  // namespace causact
