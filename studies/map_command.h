// `causact map`: the perturbation map (perturbation_map.h) from the command line; writes
// map.csv and map.json.
#pragma once

namespace CLI {
class App;
}

namespace causact {

/// Registers `map` on `app`.
void addMapCommand(CLI::App& app);

}  // namespace causact
