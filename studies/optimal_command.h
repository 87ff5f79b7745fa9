// `causact optimal --from TRIAL_DIR --cost effort|torque-change --out DIR`: the optimal
// movement matched to a recorded trial (learned_trial.h), solved by collocation
// (control/optimal/), written in the trial's time-series schema, and replayed in the full world
// open loop and tracking.
#pragma once

namespace CLI {
class App;
}

namespace causact {

/// Registers `optimal` on `app`.
void addOptimalCommand(CLI::App& app);

}  // namespace causact
