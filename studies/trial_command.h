// `causact trial`: one closed-loop trial (control/trial.h) from the command line; writes
// timeseries.csv and trial.json (trial_files.h).
#pragma once

namespace CLI {
class App;
}

namespace causact {

/// Registers `trial` on `app`.
void addTrialCommand(CLI::App& app);

}  // namespace causact
