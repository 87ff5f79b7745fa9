// `causact sweep --out DIR --seeds LIST [--config C]... [--set KEY=V1,V2]... [--jobs N]
// [--emit local|slurm|parallel]`: many curricula as one job (sweep_plan.h), run here `--jobs` at
// a time, or written as a Slurm job array or a GNU parallel command that run the same lines.
#pragma once

namespace CLI {
class App;
}

namespace causact {

/// Registers `sweep` on `app`.
void addSweepCommand(CLI::App& app);

}  // namespace causact
