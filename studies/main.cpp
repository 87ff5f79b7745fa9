// causact: the command line. main() registers the subcommands (one *_command.cpp each) and
// maps errors to exit codes: 2 for bad input, 1 for an internal failure.
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "causact/version.h"
#include "studies/bench_command.h"
#include "studies/cli_errors.h"
#include "studies/curriculum_command.h"
#include "studies/describe_command.h"
#include "studies/evaluate_command.h"
#include "studies/filmstrip_command.h"
#include "studies/map_command.h"
#include "studies/merge_command.h"
#include "studies/optimal_command.h"
#include "studies/plot_command.h"
#include "studies/scene_command.h"
#include "studies/stop_request.h"
#include "studies/study_command.h"
#include "studies/sweep_command.h"
#include "studies/train_command.h"
#include "studies/trial_command.h"

namespace {

using namespace causact;

int run(int argc, char** argv) {
  CLI::App app{"causact: effect-based motor learning on a simulated arm and tactile hand "
               "(Lee-Hand & Knott 2015)"};
  app.set_version_flag("--version", std::string(kVersion));
  app.require_subcommand(1);
  addDescribeCommand(app);
  addSceneCommand(app);
  addTrialCommand(app);
  addMapCommand(app);
  addBenchCommand(app);
  addTrainCommand(app);
  addEvaluateCommand(app);
  addCurriculumCommand(app);
  addStudyCommand(app);
  addOptimalCommand(app);
  addSweepCommand(app);
  addMergeCommand(app);
  addPlotCommand(app);
  addFilmstripCommand(app);
  if (argc > 1 && argv[1][0] != '-') {
    try {
      app.get_subcommand(argv[1]);
    } catch (const CLI::OptionNotFound&) {
      std::cerr << "causact: unknown command '" << argv[1] << "' (causact --help lists them)\n";
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);  // the chosen subcommand runs in its callback
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  } catch (const BadInput& e) {
    std::cerr << "causact: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const StopRequested& e) {
    std::cerr << "causact: stopped: " << e.what() << "\n";
    return kExitStopped;
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "causact: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
