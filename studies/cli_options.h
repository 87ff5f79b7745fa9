// Option helpers shared by the subcommands: comma lists of finite numbers, the stage list,
// and the choice of object, each parsed and checked by CLI11 so that a bad value is refused
// with a message naming the option (exit code 2) before anything runs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "learning/stage.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace causact {

/// `name` takes exactly `count` finite numbers separated by commas ("0.35,0"); with count 0,
/// one or more.
CLI::Option* addNumberList(CLI::App& command, const std::string& name, std::vector<double>& values,
                           int count, const std::string& description);

/// `--seed` takes a whole number in [0, 2^64); "-1", "2^70" and the like are refused rather
/// than wrapped around into another seed.
CLI::Option* addSeedOption(CLI::App& command, std::uint64_t& seed, const std::string& description);

/// `--resume DIR` (finish a stopped run) and `--checkpoint-every N` (exploration trials between
/// checkpoints, in [1, 10^6]) of the training commands (docs/cli.md, "Stopping and resuming").
void addResumeOptions(CLI::App& command, std::string& resume, int& checkpointEvery);

/// `name` takes a comma-separated subset of reach, simple, causative (in any order; unknown
/// names are refused).
CLI::Option* addStageList(CLI::App& command, const std::string& name,
                          std::vector<learning::Stage>& stages, const std::string& description);

/// `name` takes one object of the catalog (objectNames()) or "none".
CLI::Option* addObjectChoice(CLI::App& command, const std::string& name, std::string& object);

}  // namespace causact
