// Compliant contact between the body's spheres and the world's surfaces, with
// a broad phase that knows the scene: the default contact of every World.
//
// Simbody's contact tracker pairs every surface with every other by bounding
// spheres, and the table's half-space and the objects' capped cylinders have
// infinite ones: every one of the body's ~70 spheres went through the narrow
// phase against both at every evaluation of the equations of motion, about
// half of a trial's time. This force tests each sphere against each surface
// with an exact, cheap rejection in the surface's frame first, and skips a body's
// spheres together when a sphere bounding them all is rejected with a margin
// (so a pair is skipped only where its own test rejects it: the same touches).
//
// The force law is Simbody's Hertz circular contact (CompliantContactSubsystem
// with ContactForceGenerator::HertzCircular): Hertz elasticity, Hunt–Crossley
// dissipation and Stribeck friction, with the same material combination rules,
// contact geometry (objects/primitive_contact.h) and friction transition
// velocity. Tested against Simbody's own computation on the same states.
#pragma once

#include <vector>

#include <Simbody.h>

#include "biomech/arm_hand.h"
#include "biomech/body_contacts.h"

namespace causact {

class HandContactForce : public SimTK::Force::Custom::Implementation, public BodyContactSource {
 public:
  /// The world's surfaces are the Simbody contact surfaces on every body that
  /// is not part of `body`: half-spaces, bricks and capped cylinders
  /// (objects/primitive_contact.h); any other shape is refused
  /// (std::invalid_argument). Call after the body and the objects were added
  /// and before the topology is realized. `transitionVelocity` is the
  /// friction transition velocity [m/s].
  HandContactForce(const SimTK::SimbodyMatterSubsystem& matter, const ArmHand& body,
                   double transitionVelocity);

  std::vector<SphereContact> contacts(const SimTK::State& state) const override;

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces,
                 SimTK::Vector& mobilityForces) const override;
  /// Elastic energy stored in the contacts, (2/5) f_H x each [J].
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

  int surfaceCount() const { return static_cast<int>(surfaces_.size()); }

 private:
  enum class Shape { HalfSpace, Brick, CappedCylinder };
  struct WorldSurface {
    SimTK::MobilizedBodyIndex body;
    SimTK::Transform X_BS;   ///< surface frame S in its body [m]
    Shape shape;
    SimTK::Vec3 halfLengths{0};  ///< Brick [m]
    double radius = 0;           ///< CappedCylinder [m]
    SimTK::ContactMaterial material;
  };
  /// One sphere–surface contact: where, the force on the sphere, stored energy.
  struct Touch {
    int sphere;
    int surface;
    SimTK::Vec3 centre_G, point_G, force_G;
    double potentialEnergy;
  };
  /// Every contact that carries force at `state`, in sphere order.
  void findTouches(const SimTK::State& state, std::vector<Touch>& touches) const;

  /// A sphere bounding every one of a body's spheres, each with its own radius.
  struct BodyBound {
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 centre_B;  ///< [m]
    double radius = 0;     ///< [m]
  };
  /// Whether a sphere of radius r at c_S (in S) may reach `surface`: false only when
  /// it cannot, widened by `margin` [m].
  static bool mayReach(const WorldSurface& surface, const SimTK::Vec3& c_S, double r,
                       double margin);

  const SimTK::SimbodyMatterSubsystem& matter_;
  double transitionVelocity_;
  std::vector<BodySurface> spheres_;  ///< ArmHand::surfaces()
  std::vector<WorldSurface> surfaces_;
  std::vector<BodyBound> bounds_;     ///< one per body that carries spheres
  std::vector<int> boundOf_;          ///< bounds_ index of each sphere
};

}  // namespace causact
