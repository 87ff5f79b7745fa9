// The embodied world: table, arm and hand, and at most one target object.
#pragma once

#include <functional>
#include <memory>

#include <Simbody.h>

#include "biomech/arm_hand.h"
#include "biomech/body_contacts.h"
#include "biomech/taxel_sensor.h"
#include "objects/scene_object.h"

namespace causact {

/// Revision of what a trial simulates: body, hand and its contact geometry, objects,
/// controller defaults. Every change that alters trial outcomes bumps it. Model
/// directories record the revision they were trained in (world.json), and a build with
/// another revision refuses them instead of evaluating a network in a body it never had.
/// What each revision changed, and why: docs/world-revisions.md.
inline constexpr int kWorldRevision = 10;

/// Physical settings of the world.
struct WorldParameters {
  ArmParameters arm;
  HandParameters hand;
  BodyOptions body;
  bool gravity = true;
  double gravityAcceleration = 9.81;   ///< along −W z [m/s²]
  /// Friction transition velocity of the compliant contact model [m/s].
  double frictionTransitionVelocity = 0.01;
  /// How object surfaces meet the hand: analytic Hertz primitives (default)
  /// or elastic-foundation meshes.
  ObjectContactModel objectContact = ObjectContactModel::Hertz;
  /// Who pairs the body's spheres with the table and the object: our
  /// HandContactForce (default), or Simbody's contact tracker (the reference
  /// it is tested against, about twice as slow). Mesh objects always use Simbody's.
  SphereContactTracking handContact = SphereContactTracking::HandContactForce;
  /// Table top (Hertz half-space at z = 0) and object surfaces.
  double tableStiffness = 2.0e7;       ///< [Pa]
  double objectStiffness = 2.0e7;      ///< Hertz object surfaces (hard plastic-like) [Pa]
  double meshFoundationStiffness = 2.0e6;  ///< elastic-foundation layer of object meshes [Pa]
  double surfaceDissipation = 0.5;     ///< [s/m]
  double surfaceStaticFriction = 0.6;  ///< [-]
  double surfaceDynamicFriction = 0.5; ///< [-]
};

/// One Simbody system holding the table, the body and an object at a place.
///
/// An object is placed by building a new World: placement is part of the
/// topology, and everything that changes in a trial lives in the State made
/// by restState().
class World {
 public:
  /// Adds controller or test forces (and event triggers) before the topology
  /// is realized.
  using ForceInstaller = std::function<void(SimTK::MultibodySystem&, SimTK::GeneralForceSubsystem&,
                                            const ArmHand&)>;

  /// `object` may be null (an empty table).
  World(const WorldParameters& params, std::unique_ptr<SceneObject> object,
        const TablePlacement& at, const ForceInstaller& addForces = {});
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Arm at rest, hand relaxed, object at rest, t = 0, realized to Velocity.
  SimTK::State restState() const;

  const WorldParameters& parameters() const { return params_; }
  const SimTK::MultibodySystem& system() const { return system_; }
  SimTK::MultibodySystem& updSystem() { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  const SimTK::ContactTrackerSubsystem& tracker() const { return tracker_; }
  const SimTK::CompliantContactSubsystem& contact() const { return contact_; }
  /// The contacts on the body's spheres, from whichever pairs them.
  const BodyContactSource& bodyContacts() const { return *bodyContacts_; }
  const ArmHand& body() const { return body_; }
  /// The gravity force element, or null when gravity is off.
  const SimTK::Force::Gravity* gravity() const { return params_.gravity ? &gravity_ : nullptr; }
  const TaxelSensor& taxels() const { return *taxels_; }
  /// The target object, or null.
  const SceneObject* object() const { return object_.get(); }
  const TablePlacement& placement() const { return at_; }

 private:
  WorldParameters params_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::ContactTrackerSubsystem tracker_;
  SimTK::CompliantContactSubsystem contact_;
  SimTK::Force::Gravity gravity_;
  ArmHand body_;
  std::unique_ptr<SceneObject> object_;
  TablePlacement at_;
  std::unique_ptr<BodyContactSource> simbodyContacts_;  ///< with SphereContactTracking::Simbody
  const BodyContactSource* bodyContacts_ = nullptr;    ///< the one in use
  std::unique_ptr<TaxelSensor> taxels_;
};

}  // namespace causact
