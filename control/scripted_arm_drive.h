// Prescribed arm motion: a stiff joint servo along timed waypoints.
#pragma once

#include <vector>

#include <Simbody.h>

#include "biomech/arm_hand.h"

namespace causact {

/// A posture to be reached at a time.
struct ArmWaypoint {
  double t = 0.0;  ///< [s]
  ArmAngles q{};   ///< [rad]
};

/// Drives the three arm joints along a smooth path through waypoints with a
/// stiff PD servo, for scripted contacts in tests and replayed studies (not
/// the learner's controller). Between waypoints the reference follows a
/// smoothstep blend; before the first and after the last it holds.
class ScriptedArmDrive : public SimTK::Force::Custom::Implementation {
 public:
  ScriptedArmDrive(const ArmHand& body, std::vector<ArmWaypoint> path, double stiffness = 400.0,
                   double damping = 25.0);

  /// Reference angles and rates at time t [rad], [rad/s].
  void reference(double t, ArmAngles& q, ArmAngles& qdot) const;

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces,
                 SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const ArmHand& body_;
  std::vector<ArmWaypoint> path_;
  double kp_;  ///< [N·m/rad]
  double kd_;  ///< [N·m·s/rad]
};

}  // namespace causact
