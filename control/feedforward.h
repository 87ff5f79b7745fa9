// Model-based feed-forward torques added to the PID's command, for the counterfactual re-runs
// of the failure study: does compensating gravity, the velocity-dependent (Coriolis and
// centrifugal) terms, or the whole rigid-body dynamics rescue the trials the plain PID fails?
// (The paper, §4, blames "the simplicity of the feedback motor controller" and "complex
// Coriolis forces".)
//
// With M(q) u̇ + C(q, u) = τ + g(q) on the whole body (arm and passive hand), each torque is
// on the three arm joints [N·m], in the sign convention of JointTorques (positive accelerates
// the joint coordinate positively).
#pragma once

#include <array>
#include <optional>
#include <string>

#include <Simbody.h>

#include "biomech/arm_hand.h"
#include "control/pid_controller.h"

namespace causact {

/// Which feed-forward the controller adds to its PID command.
enum class FeedforwardKind {
  None,            ///< the plain PID (the learner's controller)
  Gravity,         ///< −g(q): the torque that holds the arm against its weight
  Velocity,        ///< C(q, u): cancels the Coriolis and centrifugal terms
  GravityVelocity, ///< both
  ComputedTorque,  ///< [M(q) a + C(q, u) − g(q)] on the arm, a = (s̈ on the arm, 0 on the hand)
};

/// Every kind, the plain PID first.
inline constexpr std::array<FeedforwardKind, 5> kFeedforwardKinds{
    FeedforwardKind::None, FeedforwardKind::Gravity, FeedforwardKind::Velocity,
    FeedforwardKind::GravityVelocity, FeedforwardKind::ComputedTorque};

/// "none", "gravity", "velocity", "gravity+velocity", "computed-torque".
const char* toString(FeedforwardKind k);
/// Inverse of toString; nullopt for any other text.
std::optional<FeedforwardKind> parseFeedforwardKind(const std::string& s);

/// The feed-forward of `kind` for `pid` on `body`; empty for None. `gravity` may be null
/// (gravity off: its terms are 0). The callable needs Stage::Velocity and holds references
/// to its arguments: they must outlive it (they live in one World).
PidController::Feedforward makeFeedforward(FeedforwardKind kind,
                                           const SimTK::SimbodyMatterSubsystem& matter,
                                           const SimTK::Force::Gravity* const& gravity,
                                           const ArmHand& body, const PidController* const& pid);

/// [M(q) a + C(q, u) − g(q)] on the arm joints for arm accelerations `armUdot` and zero hand
/// accelerations [N·m]: the torque that, with the hand's own forces left out, gives the arm
/// those accelerations. Needs Stage::Velocity.
ArmAngles calcComputedTorque(const SimTK::SimbodyMatterSubsystem& matter,
                             const SimTK::Force::Gravity* gravity, const ArmHand& body,
                             const SimTK::State& state, const ArmAngles& armUdot);

}  // namespace causact
