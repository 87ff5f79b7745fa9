// The interface every target object implements (docs/architecture.md, "The world").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Simbody.h>

#include "objects/object_event.h"

namespace causact {

/// Location of an object's base on the table, frame W [m].
struct TablePlacement {
  double x = 0.0;  ///< forward of the shoulder [m]
  double y = 0.0;  ///< left of the shoulder [m]
};

/// How object surfaces meet the hand's spheres.
enum class ObjectContactModel {
  Hertz,              ///< analytic rounded bricks and capped cylinders (primitive_contact.h)
  ElasticFoundation,  ///< fine triangle meshes with an elastic layer (contact_mesh.h)
};

/// What an object needs from the world it is added to.
struct ObjectContext {
  /// Clique shared by the table and every object surface: object parts never
  /// collide with each other or with the table, only with the hand and arm.
  SimTK::ContactCliqueId worldClique;
  /// Contact material of object surfaces.
  SimTK::ContactMaterial material;
  ObjectContactModel contactModel = ObjectContactModel::Hertz;
};

/// A target object on the table (paper §2.1, Figure 2).
///
/// Model apart from state: an object is described once, added to a system at a
/// placement, and everything that changes lives in the SimTK::State. Its one
/// configuration coordinate (`coordinate`, signed) poses it; the magnitude of its
/// event (`displacement`, derived from the coordinate) is what the action-recognition
/// module reads; it is 0 at rest and grows with the object's event.
class SceneObject {
 public:
  virtual ~SceneObject() = default;

  /// Short name used on the command line: "cylinder", "lever", "door", "plates".
  virtual std::string name() const = 0;
  /// The event this object affords, or nullopt for the rigid cylinder.
  virtual std::optional<ObjectEvent> affordedEvent() const = 0;

  /// Adds bodies, joints, springs, stops, contact surfaces and decorations.
  /// Called once, before realizeTopology().
  virtual void addTo(SimTK::SimbodyMatterSubsystem& matter,
                     SimTK::GeneralForceSubsystem& forces,
                     const TablePlacement& at, const ObjectContext& ctx) = 0;

  /// Puts the object in its rest configuration in `state` (q and u).
  virtual void resetState(SimTK::State& state) const = 0;

  /// The object's own configuration coordinate, 0 at rest, positive in the
  /// direction of its event: lever bend angle [rad], door opening angle [rad],
  /// plate compression [m]. 0 for the cylinder. Needs Stage::Position.
  virtual double displacement(const SimTK::State& state) const = 0;
  /// Time derivative of displacement(). Needs Stage::Velocity.
  virtual double displacementRate(const SimTK::State& state) const = 0;
  /// The moving body's mobilizer coordinate, signed, 0 at rest: what displacement() is
  /// computed from (the lever's signed angle, whose sign displacement() drops) and what
  /// poses the object again (setCoordinate) [rad] or [m]. 0 for the cylinder.
  virtual double coordinate(const SimTK::State& state) const = 0;
  /// Poses the object at mobilizer coordinate `q` (as coordinate() returns it), at rest
  /// (rate 0); no effect on the cylinder. Invalidates Stage::Position.
  virtual void setCoordinate(SimTK::State& state, double q) const = 0;

  /// Every mobilized body that belongs to the object (for the retina mask).
  virtual std::vector<SimTK::MobilizedBodyIndex> bodies() const = 0;
  /// A point that stands for the object, in Ground [m]: the centre of its
  /// visible volume at rest (used for the retina's depth). Needs Stage::Position.
  virtual SimTK::Vec3 referencePoint(const SimTK::State& state) const = 0;
  /// The mobilized body that moves when the object undergoes its event, or
  /// invalid for the cylinder; external pushes in tests are applied to it.
  virtual SimTK::MobilizedBodyIndex movingBody() const = 0;
};

}  // namespace causact
