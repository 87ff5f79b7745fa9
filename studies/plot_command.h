// `causact plot trial DIR --out FILE.png`: the dynamics figure of a recorded trial, drawn by
// notebooks_data/plot_trial.py from the directory's timeseries.csv and trial.json.
#pragma once

namespace CLI {
class App;
}

#include <string>

namespace causact {

/// Draws the dynamics figure of trial directory `trial` into `png`.
/// @throws BadInput if the directory is missing or malformed, or `png` exists and not
/// `overwrite`; nothing is written then.
void plotTrial(const std::string& trial, const std::string& png, bool overwrite = false);

/// Registers `plot` and its figures on `app`.
void addPlotCommand(CLI::App& app);

}  // namespace causact
