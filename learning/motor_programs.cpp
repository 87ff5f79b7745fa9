#include "learning/motor_programs.h"

#include <cmath>

namespace causact::learning {

MotorProgramSelection selectMotorProgram(
    const std::array<double, kMotorProgramCount>& activation) {
  int best = 0;
  for (int i = 1; i < kMotorProgramCount; ++i)
    if (std::isfinite(activation[i]) &&
        (!std::isfinite(activation[best]) || activation[i] > activation[best]))
      best = i;
  MotorProgramSelection s;
  s.winner = static_cast<MotorProgram>(best);
  s.enabled = getEnabledNetwork(s.winner);
  s.activity[best] = 1.0;
  return s;
}

EnabledNetwork getEnabledNetwork(MotorProgram p) {
  return p == MotorProgram::Cause ? EnabledNetwork::CausativeAction : EnabledNetwork::SimpleAction;
}

std::array<double, kMotorProgramCount> makeMotorProgramInput(MotorProgram p) {
  std::array<double, kMotorProgramCount> a{};
  a[static_cast<int>(p)] = 1.0;
  return a;
}

MotorProgram toMotorProgram(SimpleProgram p) { return static_cast<MotorProgram>(static_cast<int>(p)); }

std::optional<SimpleProgram> toSimpleProgram(MotorProgram p) {
  if (p == MotorProgram::Cause) return std::nullopt;
  return static_cast<SimpleProgram>(static_cast<int>(p));
}

const char* getName(MotorProgram p) {
  switch (p) {
    case MotorProgram::Grasp: return "grasp";
    case MotorProgram::Slap: return "slap";
    case MotorProgram::Punch: return "punch";
    case MotorProgram::Cause: return "cause";
  }
  return "?";
}

const char* getName(SimpleProgram p) { return getName(toMotorProgram(p)); }

const char* getName(CausativeAction a) {
  switch (a) {
    case CausativeAction::Squash: return "squash";
    case CausativeAction::Bend: return "bend";
    case CausativeAction::Open: return "open";
  }
  return "?";
}

}  // namespace causact::learning
