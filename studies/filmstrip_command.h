// `causact filmstrip --trial DIR --frames N --out FILE.png`: N instants of a recorded trial
// rendered offscreen (scene_command.h) and tiled with their times (the paper's Figure 8).
#pragma once

namespace CLI {
class App;
}

namespace causact {

/// Registers `filmstrip` on `app`.
void addFilmstripCommand(CLI::App& app);

}  // namespace causact
