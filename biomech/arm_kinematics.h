// Closed-form kinematics of the arm to the palm, without Simbody.
#pragma once

#include <array>
#include <optional>

#include "biomech/arm_parameters.h"
#include "biomech/hand_parameters.h"

namespace causact {

/// Palm centre (centre of the palmar face) in W [m] at arm angles q, with the
/// wrist neutral. Frames and signs as in ArmAngles.
std::array<double, 3> palmCentreAt(const ArmParameters& arm, const HandParameters& hand,
                                   const ArmAngles& q);

/// Arm angles that put the palm centre at p_W [m] (wrist neutral), on the
/// branch with positive elbow flexion; nullopt if p_W is out of reach.
std::optional<ArmAngles> solvePalmCentre(const ArmParameters& arm, const HandParameters& hand,
                                         const std::array<double, 3>& p_W);

}  // namespace causact
