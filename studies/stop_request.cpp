#include "studies/stop_request.h"

#include <csignal>

namespace causact {

namespace {

volatile std::sig_atomic_t stopAsked = 0;

extern "C" void onStopSignal(int signal) {
  stopAsked = 1;
  std::signal(signal, SIG_DFL);  // a second one ends the process
}

}  // namespace

void installStopHandlers() {
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
}

bool isStopRequested() { return stopAsked != 0; }

void requestStop() { stopAsked = 1; }

}  // namespace causact
