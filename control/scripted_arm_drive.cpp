#include "control/scripted_arm_drive.h"

#include <stdexcept>

namespace causact {

ScriptedArmDrive::ScriptedArmDrive(const ArmHand& body, std::vector<ArmWaypoint> path,
                                   double stiffness, double damping)
    : body_(body), path_(std::move(path)), kp_(stiffness), kd_(damping) {
  if (path_.empty()) throw std::invalid_argument("ScriptedArmDrive: empty path");
  for (std::size_t i = 1; i < path_.size(); ++i)
    if (!(path_[i].t > path_[i - 1].t))
      throw std::invalid_argument("ScriptedArmDrive: waypoint times must increase");
}

void ScriptedArmDrive::reference(double t, ArmAngles& q, ArmAngles& qdot) const {
  qdot = {0, 0, 0};
  if (t <= path_.front().t) {
    q = path_.front().q;
    return;
  }
  for (std::size_t i = 1; i < path_.size(); ++i) {
    const ArmWaypoint& a = path_[i - 1];
    const ArmWaypoint& b = path_[i];
    if (t > b.t) continue;
    const double T = b.t - a.t;
    const double s = (t - a.t) / T;
    const double blend = s * s * (3 - 2 * s);
    const double rate = 6 * s * (1 - s) / T;
    for (int j = 0; j < 3; ++j) {
      q[j] = a.q[j] + blend * (b.q[j] - a.q[j]);
      qdot[j] = rate * (b.q[j] - a.q[j]);
    }
    return;
  }
  q = path_.back().q;
}

void ScriptedArmDrive::calcForce(const SimTK::State& state,
                                 SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                                 SimTK::Vector& mobilityForces) const {
  ArmAngles qr, qdr;
  reference(state.getTime(), qr, qdr);
  const ArmAngles q = body_.armAngles(state);
  const ArmAngles u = body_.armRates(state);
  const auto ux = body_.armUIndices(state);
  for (int j = 0; j < 3; ++j) mobilityForces[ux[j]] += kp_ * (qr[j] - q[j]) + kd_ * (qdr[j] - u[j]);
}

}  // namespace causact
