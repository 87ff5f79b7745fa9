// Motor-program selection: grasp, slap, punch and cause compete; the single winner's
// enable signal turns on the network it feeds (paper §2.3.2 end, §2.3.3).
#pragma once

#include <array>
#include <optional>

#include "learning/stage_world.h"

namespace causact::learning {

/// The motor programs; "cause" is a program in its own right (paper §2.3.3).
enum class MotorProgram { Grasp, Slap, Punch, Cause };
inline constexpr int kMotorProgramCount = 4;

/// The network a motor program's enable signal turns on.
enum class EnabledNetwork { SimpleAction, CausativeAction };

/// Result of the competition among motor programs.
struct MotorProgramSelection {
  MotorProgram winner = MotorProgram::Grasp;
  EnabledNetwork enabled = EnabledNetwork::SimpleAction;
  std::array<double, kMotorProgramCount> activity{};  ///< after competition: winner 1, others 0
};

/// Winner-take-all over activations indexed by MotorProgram (lowest index on a tie;
/// non-finite activations never win unless all are). "cause" enables the causative-action
/// network, grasp/slap/punch the simple-action network.
MotorProgramSelection selectMotorProgram(const std::array<double, kMotorProgramCount>& activation);

/// The network `p` enables.
EnabledNetwork getEnabledNetwork(MotorProgram p);
/// One-hot activation of `p`.
std::array<double, kMotorProgramCount> makeMotorProgramInput(MotorProgram p);
MotorProgram toMotorProgram(SimpleProgram p);
/// The simple program `p` is, or nothing for "cause".
std::optional<SimpleProgram> toSimpleProgram(MotorProgram p);
const char* getName(MotorProgram p);
const char* getName(SimpleProgram p);
const char* getName(CausativeAction a);

}  // namespace causact::learning
