// `causact study failures|dynamics`: the failure study (failure_study.h) and the dynamics study
// (dynamics_study.h) from the command line.
#pragma once

namespace CLI {
class App;
}

namespace causact {

/// Registers `study` and its studies on `app`.
void addStudyCommand(CLI::App& app);

}  // namespace causact
