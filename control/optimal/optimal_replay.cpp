#include "control/optimal/optimal_replay.h"

#include <algorithm>

namespace causact::optimal {

const char* toString(ReplayMode m) {
  return m == ReplayMode::OpenLoop ? "open-loop" : "tracking";
}

OptimalReplay::OptimalReplay(std::shared_ptr<const OptimalMovement> movement, ReplayMode mode,
                             const PidGains& gains)
    : movement_(std::move(movement)), mode_(mode), gains_(gains) {}

ArmAngles OptimalReplay::torque(double t, const ArmAngles& q, const ArmAngles& u) const {
  const double T = movement_->trajectory().duration();
  const double at = std::clamp(t, 0.0, T);
  // the interpolants once per call: the command runs at every right-hand side
  const Eigen::VectorXd x = movement_->trajectory().state(at);
  const Eigen::Vector3d tau =
      movement_->problem().torques(x, movement_->trajectory().control(at));
  ArmAngles out{tau[0], tau[1], tau[2]};
  if (mode_ == ReplayMode::Tracking) {
    const Eigen::Vector3d qRef = x.head<3>();
    const Eigen::Vector3d uRef = t <= T ? Eigen::Vector3d(x.segment<3>(3)) : Eigen::Vector3d::Zero();
    for (int j = 0; j < 3; ++j)
      out[j] += gains_.kp[j] * (qRef[j] - q[j]) + gains_.kd[j] * (uRef[j] - u[j]);
  }
  return out;
}

std::string OptimalReplay::describe() const {
  return std::string("optimal ") + toString(movement_->problem().cost()) + ", " + toString(mode_);
}

TrialSpec makeReplaySpec(const TrialSpec& learned, std::shared_ptr<const OptimalMovement> movement,
                         ReplayMode mode) {
  TrialSpec spec = learned;
  const PidGains gains = learned.pid;
  spec.pid.scaleFeedback(0.0);  // the command alone, within the torque limits
  spec.feedforward = FeedforwardKind::None;
  spec.stopAtFullTouch = false;
  const Eigen::Vector3d end = movement->angles(movement->trajectory().duration());
  spec.schedule.goal = {end[0], end[1], end[2]};
  spec.schedule.perturbations.clear();
  spec.command = std::make_shared<OptimalReplay>(std::move(movement), mode, gains);
  return spec;
}

}  // namespace causact::optimal
