#include "control/feedforward.h"

#include "control/joint_torques.h"

namespace causact {

using namespace SimTK;

const char* toString(FeedforwardKind k) {
  switch (k) {
    case FeedforwardKind::None: return "none";
    case FeedforwardKind::Gravity: return "gravity";
    case FeedforwardKind::Velocity: return "velocity";
    case FeedforwardKind::GravityVelocity: return "gravity+velocity";
    case FeedforwardKind::ComputedTorque: return "computed-torque";
  }
  return "?";
}

std::optional<FeedforwardKind> parseFeedforwardKind(const std::string& s) {
  for (FeedforwardKind k : kFeedforwardKinds)
    if (s == toString(k)) return k;
  return std::nullopt;
}

ArmAngles calcComputedTorque(const SimbodyMatterSubsystem& matter, const Force::Gravity* gravity,
                             const ArmHand& body, const State& state, const ArmAngles& armUdot) {
  const Vector noMobility(state.getNU(), Real(0));
  const Vector_<SpatialVec> bodyForces =
      gravity ? gravity->getBodyForces(state)
              : Vector_<SpatialVec>(matter.getNumBodies(), SpatialVec(Vec3(0), Vec3(0)));
  Vector udot(state.getNU(), Real(0));
  const auto ux = body.armUIndices(state);
  for (int j = 0; j < 3; ++j) udot[ux[j]] = armUdot[j];
  // residual = M u̇ + C − (J^T of gravity's body forces)
  Vector residual;
  matter.calcResidualForceIgnoringConstraints(state, noMobility, bodyForces, udot, residual);
  return {residual[ux[0]], residual[ux[1]], residual[ux[2]]};
}

PidController::Feedforward makeFeedforward(FeedforwardKind kind, const SimbodyMatterSubsystem& matter,
                                           const Force::Gravity* const& gravity,
                                           const ArmHand& body, const PidController* const& pid) {
  auto minus = [](const ArmAngles& a) { return ArmAngles{-a[0], -a[1], -a[2]}; };
  switch (kind) {
    case FeedforwardKind::None:
      return {};
    case FeedforwardKind::Gravity:
      return [&, minus](const State& s) { return minus(calcGravityTorque(matter, gravity, body, s)); };
    case FeedforwardKind::Velocity:  // calcCoriolisTorque is −C
      return [&, minus](const State& s) { return minus(calcCoriolisTorque(matter, body, s)); };
    case FeedforwardKind::GravityVelocity:
      return [&, minus](const State& s) {
        const ArmAngles g = calcGravityTorque(matter, gravity, body, s);
        const ArmAngles c = calcCoriolisTorque(matter, body, s);
        return minus(ArmAngles{g[0] + c[0], g[1] + c[1], g[2] + c[2]});
      };
    case FeedforwardKind::ComputedTorque:
      return [&](const State& s) {
        return calcComputedTorque(matter, gravity, body, s, pid->calcSetPointAcceleration(s));
      };
  }
  return {};
}

}  // namespace causact
