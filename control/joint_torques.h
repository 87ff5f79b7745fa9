// What acts on the three arm joints: the decomposition studies plot.
#pragma once

#include <Simbody.h>

#include "biomech/arm_hand.h"

namespace causact {

/// Generalized forces on the arm joints at one state [N·m], all with the sign
/// of a torque that accelerates the joint coordinate positively.
struct JointTorques {
  ArmAngles pid{};       ///< applied by the feedback controller
  ArmAngles gravity{};   ///< gravity's generalized force
  ArmAngles coriolis{};  ///< −C(q, u): Coriolis, centrifugal and gyroscopic terms
};

/// Gravity's generalized force on the arm joints (J^T of gravity's body
/// forces). Needs Stage::Position. Zero if `gravity` is null.
ArmAngles calcGravityTorque(const SimTK::SimbodyMatterSubsystem& matter,
                            const SimTK::Force::Gravity* gravity, const ArmHand& body,
                            const SimTK::State& state);

/// −C(q, u) on the arm joints: the velocity-dependent inertial generalized
/// force of the whole body (hand motion included), from Simbody's inverse
/// dynamics with zero applied forces and zero udot. Needs Stage::Velocity.
ArmAngles calcCoriolisTorque(const SimTK::SimbodyMatterSubsystem& matter, const ArmHand& body,
                             const SimTK::State& state);

}  // namespace causact
