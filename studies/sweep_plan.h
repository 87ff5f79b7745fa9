// The table of runs of a sweep: configurations × parameter values × seeds, each one
// `causact curriculum` in its own directory, written as shell command lines that the local
// runner, GNU parallel and a Slurm job array all run unchanged. A line skips a run whose
// directory holds a complete result (its run.json, which the curriculum writes last) and
// removes an incomplete one before running it again.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace causact {

/// One parameter swept: a dotted key of the configuration file format (e.g. "reach.hidden")
/// and the values it takes, each as JSON text ("3", "0.5", "true", "\"door\"").
struct SweptParameter {
  std::string key;
  std::vector<std::string> values;
};

/// What to sweep.
struct SweepRequest {
  std::string out;                        ///< sweep directory
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> configs{"default"};  ///< preset names or configuration files
  std::vector<SweptParameter> parameters;
  int threads = 1;                        ///< `--threads` of each curriculum
  int trials = 0;                         ///< `--trials` of each curriculum; 0: its default
  std::string binary;                     ///< the causact executable the lines run
};

/// One run of the table.
struct SweepRun {
  int index = 0;
  std::string name;        ///< its directory under <out>/runs/
  std::string config;      ///< the base configuration as given
  std::string configFile;  ///< the configuration file the run uses (absolute), or a preset name
  std::vector<std::pair<std::string, std::string>> settings;  ///< swept key = value
  std::uint64_t seed = 0;
  std::string dir;         ///< absolute run directory
  std::string command;     ///< the shell line that makes it
};

/// "1-6", "101-120,7,11": seeds in the order given, without repeats.
/// @throws BadInput naming `--seeds` for anything else.
std::vector<std::uint64_t> parseSeedList(const std::string& text);

/// "reach.hidden=3,6": a parameter and its values (numbers, true/false, or bare words taken as
/// strings).
/// @throws BadInput naming `--set`.
SweptParameter parseSweptParameter(const std::string& text);

/// The runs, in order config × parameter values (the last parameter fastest) × seeds, with the
/// derived configuration files they need (path, JSON text) under <out>/configs/. Every
/// configuration is checked as `--config` would check it (a bad key or value is refused).
/// @throws BadInput naming the option at fault.
std::vector<SweepRun> planSweep(const SweepRequest& request,
                                std::vector<std::pair<std::string, std::string>>& configFiles);

/// runs.csv: index, name, config, each swept key, seed, dir, command.
std::string runsCsv(const std::vector<SweepRun>& runs, const std::vector<SweptParameter>& parameters);

}  // namespace causact
