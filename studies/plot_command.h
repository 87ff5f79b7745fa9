// `causact plot trial DIR --out FILE.png`: the dynamics figure of a recorded trial, drawn by
// notebooks_data/plot_trial.py from the directory's timeseries.csv and trial.json.
#pragma once

namespace CLI {
class App;
}

namespace causact {

/// Registers `plot` and its figures on `app`.
void addPlotCommand(CLI::App& app);

}  // namespace causact
