// Playing an optimal movement back in the full world (passive compliant hand, contact, the
// object): open loop, the optimal torque alone; or tracking, the optimal torque as feed-forward
// with the PID's proportional and derivative gains on the error from the optimal joint path
// (no integral: the feed-forward already holds the arm against gravity). After the optimized
// interval the open-loop replay holds the last torque, the tracking replay the last posture
// at rest with the last torque.
#pragma once

#include <memory>

#include "control/arm_command.h"
#include "control/optimal/optimal_movement.h"
#include "control/trial.h"

namespace causact::optimal {

enum class ReplayMode { OpenLoop, Tracking };

/// "open-loop", "tracking".
const char* toString(ReplayMode m);

class OptimalReplay : public ArmCommand {
 public:
  OptimalReplay(std::shared_ptr<const OptimalMovement> movement, ReplayMode mode,
                const PidGains& gains);
  ArmAngles torque(double t, const ArmAngles& q, const ArmAngles& u) const override;
  std::string describe() const override;

 private:
  std::shared_ptr<const OptimalMovement> movement_;
  ReplayMode mode_;
  PidGains gains_;
};

/// `learned`'s world, object, placement, duration, integrator and torque limits, with the
/// PID's feedback off, no perturbations, and the replay of `movement` as its command.
TrialSpec makeReplaySpec(const TrialSpec& learned, std::shared_ptr<const OptimalMovement> movement,
                         ReplayMode mode);

}  // namespace causact::optimal
