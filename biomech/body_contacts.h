// The contacts on the body's spheres at a state, whoever computes them.
#pragma once

#include <vector>

#include <Simbody.h>

namespace causact {

/// One contact on one of the body's spheres (ArmHand::surfaces()), frame W.
struct SphereContact {
  int surface = -1;                 ///< index into ArmHand::surfaces()
  SimTK::MobilizedBodyIndex other;  ///< the body it touches (Ground for the table)
  SimTK::Vec3 centre{0};            ///< the sphere's centre [m]
  SimTK::Vec3 point{0};             ///< where the contact force acts [m]
  SimTK::Vec3 force{0};             ///< contact force on the sphere [N]
};

/// Where contacts on the body come from: Simbody's compliant contact
/// (SimbodyBodyContacts) or HandContactForce.
class BodyContactSource {
 public:
  virtual ~BodyContactSource() = default;
  /// Every contact that carries force at `state` (realized to Stage::Velocity or later).
  virtual std::vector<SphereContact> contacts(const SimTK::State& state) const = 0;
};

}  // namespace causact
