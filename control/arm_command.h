// A torque command on the three arm joints given from outside the learner's controller, for
// replaying a planned movement in the full world (the optimal-trajectory baselines): the trial
// runs it through the PID's feed-forward hook, with the PID's own feedback switched off by the
// caller (PidGains::scaleFeedback(0)) or left on.
#pragma once

#include <string>

#include "biomech/arm_parameters.h"

namespace causact {

class ArmCommand {
 public:
  virtual ~ArmCommand() = default;
  /// The torque at time t [s] in state (q [rad], u [rad/s]) [N·m], before the PID's saturation.
  virtual ArmAngles torque(double t, const ArmAngles& q, const ArmAngles& u) const = 0;
  /// A short name for trial.json (e.g. "optimal effort, open loop").
  virtual std::string describe() const = 0;
};

}  // namespace causact
