#include "control/pid_controller.h"

#include <algorithm>
#include <cmath>

namespace causact {

using namespace SimTK;

PidController::PidController(const SimbodyMatterSubsystem& matter, const ArmHand& body,
                             PidGains gains, Feedforward feedforward)
    : matter_(matter), body_(body), gains_(gains), feedforward_(std::move(feedforward)) {}

void PidController::realizeTopology(State& state) const {
  goalIx_ = matter_.allocateDiscreteVariable(state, Stage::Dynamics,
                                             new Value<Vec3>(Vec3(body_.arm().rest.data())));
  Vector z(filtered() ? 9 : 3, Real(0));
  if (filtered())
    for (int j = 0; j < 3; ++j) z[3 + j] = body_.arm().rest[j];
  zIx_ = matter_.allocateZ(state, z);
}

ArmAngles PidController::getSetPoint(const State& state) const {
  if (!filtered()) return getGoal(state);
  const Vector& z = matter_.getZ(state);
  return {z[zIx_ + 3], z[zIx_ + 4], z[zIx_ + 5]};
}

ArmAngles PidController::getSetPointRate(const State& state) const {
  if (!filtered()) return {0.0, 0.0, 0.0};
  const Vector& z = matter_.getZ(state);
  return {z[zIx_ + 6], z[zIx_ + 7], z[zIx_ + 8]};
}

void PidController::setSetPoint(State& state, const ArmAngles& s) const {
  if (!filtered()) return;
  Vector& z = matter_.updZ(state);
  for (int j = 0; j < 3; ++j) {
    z[zIx_ + 3 + j] = s[j];
    z[zIx_ + 6 + j] = 0.0;
  }
}

void PidController::setGoal(State& state, const ArmAngles& goal) const {
  Value<Vec3>::updDowncast(matter_.updDiscreteVariable(state, goalIx_)) = Vec3(goal.data());
}

void PidController::jumpToGoal(State& state, const ArmAngles& goal) const {
  setGoal(state, goal);
  setSetPoint(state, goal);
}

ArmAngles PidController::getGoal(const State& state) const {
  const Vec3& g = Value<Vec3>::downcast(matter_.getDiscreteVariable(state, goalIx_));
  return {g[0], g[1], g[2]};
}

ArmAngles PidController::getIntegral(const State& state) const {
  const Vector& z = matter_.getZ(state);
  return {z[zIx_], z[zIx_ + 1], z[zIx_ + 2]};
}

void PidController::setIntegral(State& state, const ArmAngles& z) const {
  Vector& zs = matter_.updZ(state);
  for (int j = 0; j < 3; ++j) zs[zIx_ + j] = z[j];
}

void PidController::command(const State& state, ArmAngles& raw, ArmAngles& applied) const {
  const ArmAngles s = getSetPoint(state), sd = getSetPointRate(state);
  const ArmAngles q = body_.armAngles(state);
  const ArmAngles u = body_.armRates(state);
  const ArmAngles z = getIntegral(state);
  ArmAngles ff{0, 0, 0};
  if (feedforward_) ff = feedforward_(state);
  for (int j = 0; j < 3; ++j) {
    raw[j] = gains_.kp[j] * (s[j] - q[j]) + gains_.ki[j] * z[j] - gains_.kd[j] * (u[j] - sd[j]) +
             ff[j];
    applied[j] = std::clamp(raw[j], -gains_.torqueLimit[j], gains_.torqueLimit[j]);
  }
}

ArmAngles PidController::calcSetPointAcceleration(const State& state) const {
  if (!filtered()) return {0, 0, 0};
  const ArmAngles g = getGoal(state), s = getSetPoint(state), sd = getSetPointRate(state);
  const double w = gains_.setPointOmega;
  ArmAngles a;
  for (int j = 0; j < 3; ++j) a[j] = w * w * (g[j] - s[j]) - 2.0 * w * sd[j];
  return a;
}

ArmAngles PidController::calcTorque(const State& state) const {
  ArmAngles raw, applied;
  command(state, raw, applied);
  return applied;
}

void PidController::calcForce(const State& state, Vector_<SpatialVec>&, Vector_<Vec3>&,
                              Vector& mobilityForces) const {
  const ArmAngles tau = calcTorque(state);
  const auto ux = body_.armUIndices(state);
  for (int j = 0; j < 3; ++j) mobilityForces[ux[j]] += tau[j];
}

void PidController::realizeAcceleration(const State& state) const {
  ArmAngles raw, applied;
  command(state, raw, applied);
  const ArmAngles s = getSetPoint(state), sd = getSetPointRate(state);
  const ArmAngles sdd = calcSetPointAcceleration(state);
  const ArmAngles q = body_.armAngles(state);
  Vector& zdot = matter_.updZDot(state);
  for (int j = 0; j < 3; ++j) {
    if (filtered()) {
      zdot[zIx_ + 3 + j] = sd[j];
      zdot[zIx_ + 6 + j] = sdd[j];
    }
    const double e = s[j] - q[j];
    const bool saturated = raw[j] != applied[j];
    // integrate near the set-point, and never to drive a saturated torque further out
    const bool hold = std::abs(e) > gains_.integralBand || (saturated && e * raw[j] > 0);
    zdot[zIx_ + j] = hold ? 0.0 : e;
  }
}

}  // namespace causact
