#include "control/joint_torques.h"

namespace causact {

using namespace SimTK;

ArmAngles calcGravityTorque(const SimbodyMatterSubsystem& matter, const Force::Gravity* gravity,
                            const ArmHand& body, const State& state) {
  if (!gravity) return {0, 0, 0};
  Vector f;
  matter.multiplyBySystemJacobianTranspose(state, gravity->getBodyForces(state), f);
  const auto ux = body.armUIndices(state);
  return {f[ux[0]], f[ux[1]], f[ux[2]]};
}

ArmAngles calcCoriolisTorque(const SimbodyMatterSubsystem& matter, const ArmHand& body,
                             const State& state) {
  const int nb = matter.getNumBodies();
  const Vector noMobility(state.getNU(), Real(0));
  const Vector_<SpatialVec> noBody(nb, SpatialVec(Vec3(0), Vec3(0)));
  const Vector noUdot(state.getNU(), Real(0));
  Vector residual;
  matter.calcResidualForceIgnoringConstraints(state, noMobility, noBody, noUdot, residual);
  const auto ux = body.armUIndices(state);
  return {-residual[ux[0]], -residual[ux[1]], -residual[ux[2]]};
}

}  // namespace causact
