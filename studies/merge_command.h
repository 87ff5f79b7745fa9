// `causact merge DIR... --out DIR [--allow-mixed]`: many curricula summarised per configuration
// over seeds (merged_runs.h): merged.csv, merged.json and Figure 7 with confidence intervals.
#pragma once

namespace CLI {
class App;
}

namespace causact {

/// Registers `merge` on `app`.
void addMergeCommand(CLI::App& app);

}  // namespace causact
