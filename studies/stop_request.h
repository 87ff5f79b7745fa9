// Clean stops (docs/cli.md, "Stopping and resuming"): SIGINT or SIGTERM asks a training run
// to finish its current batch, write a checkpoint and exit with kExitStopped; a second
// signal stops at once.
#pragma once

#include <stdexcept>
#include <string>

namespace causact {

/// Makes SIGINT and SIGTERM set the stop request instead of ending the process; the first
/// one restores the default action, so a second signal ends it at once.
void installStopHandlers();

/// Whether a stop was asked for (by a signal, or requestStop()).
bool isStopRequested();

/// Asks for a stop as a signal does (tests).
void requestStop();

/// Thrown once the checkpoint is written after a stop request; `what()` says how to resume.
class StopRequested : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace causact
