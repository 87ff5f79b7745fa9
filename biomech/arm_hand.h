// The body: a 3-DOF arm driven by joint torques, with a passive compliant hand.
#pragma once

#include <vector>

#include <Simbody.h>

#include "biomech/arm_parameters.h"
#include "biomech/hand_parameters.h"
#include "biomech/taxel_layout.h"

namespace causact {

/// What to include when the body is added to a system (tests switch parts off).
struct BodyOptions {
  bool damping = true;   ///< joint viscosity and stop dissipation
  bool contact = true;   ///< taxel and sleeve contact surfaces
  bool stops = true;     ///< compliant joint-limit stops
};

/// Who pairs the body's contact spheres with the world's surfaces.
enum class SphereContactTracking {
  /// The spheres are only described (ArmHand::surfaces()); HandContactForce
  /// meets them with the world's surfaces (the default, and fast).
  HandContactForce,
  /// The spheres are Simbody contact surfaces too, so Simbody's contact tracker
  /// pairs them with every other surface (needed for mesh objects; the
  /// reference HandContactForce is tested against).
  Simbody,
};

/// One contact sphere of the body: which body, where, its skin, and the taxel
/// it is (−1 for the non-sensing sleeve spheres on the arm).
struct BodySurface {
  SimTK::MobilizedBodyIndex body;
  int ordinal = -1;         ///< its index among the body's Simbody contact surfaces, or −1
  int taxel = -1;
  SimTK::Vec3 centre_B{0};  ///< sphere centre in the body frame [m]
  double radius = 0;        ///< [m]
  SimTK::ContactMaterial material;
};

/// The arm and hand (paper §2.1; docs/architecture.md, "The world").
///
/// Shoulder: MobilizedBody::Universal (azimuth about W z, then pitch); elbow:
/// MobilizedBody::Pin; both actuated only by applied joint torques and the
/// compliant stops. Wrist: passive Universal (flexion, deviation) held by
/// spring–dampers. Digits: thumb and three fingers, two phalanges each, on
/// passive Pin joints with spring–dampers at a relaxed rest posture. Taxels
/// are spheres that are both contact geometry and pressure sensors.
///
/// Model apart from state: the description does not change after addTo();
/// posture and velocity live in the SimTK::State.
class ArmHand {
 public:
  ArmHand(ArmParameters arm = {}, HandParameters hand = {});

  /// Adds bodies, joints, passive forces, decorations and contact spheres.
  /// With SphereContactTracking::Simbody the spheres become Simbody contact
  /// surfaces that join `clique`, so the hand never collides with itself.
  void addTo(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
             SimTK::ContactCliqueId clique, const BodyOptions& options = {},
             SphereContactTracking tracking = SphereContactTracking::Simbody);

  const ArmParameters& arm() const { return arm_; }
  const HandParameters& hand() const { return hand_; }
  const TaxelLayout& taxels() const { return layout_; }
  const std::vector<BodySurface>& surfaces() const { return surfaces_; }

  /// Rest posture: arm at ArmParameters::rest, wrist neutral, digits relaxed, at rest.
  void setRestState(SimTK::State& state) const;

  ArmAngles armAngles(const SimTK::State& state) const;  ///< q (3) [rad]
  ArmAngles armRates(const SimTK::State& state) const;   ///< qdot (3) [rad/s]
  void setArmAngles(SimTK::State& state, const ArmAngles& q) const;
  /// The passive hand's angles [rad]: wrist flexion and deviation, then each digit's base
  /// and distal flexion (HandParameters::digits order); passiveDofs() of them.
  std::vector<double> handAngles(const SimTK::State& state) const;
  /// Sets them. @throws std::invalid_argument if there are not passiveDofs() of them.
  void setHandAngles(SimTK::State& state, const std::vector<double>& angles) const;
  /// Indices of the three arm mobilities in the system's u vector.
  std::array<SimTK::UIndex, 3> armUIndices(const SimTK::State& state) const;

  /// Centre of the palm's palmar face, W [m] (the "hand position"). Stage::Position.
  SimTK::Vec3 palmCentre(const SimTK::State& state) const;
  /// Wrist joint centre, W [m]. Stage::Position.
  SimTK::Vec3 wristCentre(const SimTK::State& state) const;

  const SimTK::MobilizedBody& upperArm() const { return upperArm_; }
  const SimTK::MobilizedBody& forearm() const { return forearm_; }
  const SimTK::MobilizedBody& palm() const { return palm_; }
  /// Proximal and distal phalanx of digit d.
  const SimTK::MobilizedBody& proximal(int d) const { return proximal_[d]; }
  const SimTK::MobilizedBody& distal(int d) const { return distal_[d]; }
  /// Every body of the arm and hand.
  std::vector<SimTK::MobilizedBodyIndex> bodies() const;

  static constexpr int kActuatedDofs = 3;
  /// Passive degrees of freedom of the hand: wrist (2) + two per digit.
  int passiveDofs() const { return 2 + 2 * static_cast<int>(hand_.digits.size()); }

 private:
  const SimTK::MobilizedBody& partBody(HandPart part, int digit) const;

  ArmParameters arm_;
  HandParameters hand_;
  TaxelLayout layout_;
  SimTK::MobilizedBody::Universal upperArm_;
  SimTK::MobilizedBody::Pin forearm_;
  SimTK::MobilizedBody::Universal palm_;
  std::vector<SimTK::MobilizedBody::Pin> proximal_;
  std::vector<SimTK::MobilizedBody::Pin> distal_;
  std::vector<BodySurface> surfaces_;
};

}  // namespace causact
