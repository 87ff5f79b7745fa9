// What the articulated objects share: a base welded to the table and one moving body on a
// one-coordinate mobilizer (Pin or Slider), with a linear spring, a damper and compliant
// stops on that coordinate (paper §2.1, Fig. 2).
#pragma once

#include <string>
#include <vector>

#include <Simbody.h>

#include "objects/object_description.h"
#include "objects/scene_object.h"

namespace causact {

/// How the magnitude of an object's event (SceneObject::displacement) follows from its
/// mobilizer coordinate q.
enum class EventSense {
  Increasing,  ///< displacement = q (the door's opening angle)
  Decreasing,  ///< displacement = −q (the plates' compression, −slider length)
  EitherWay,   ///< displacement = |q| (the lever, bent either way)
};

/// The restoring spring, damper and compliant joint-limit stops on the coordinate q.
/// Units are those of q: [rad] with [N·m/rad], or [m] with [N/m].
struct CoordinateSpring {
  double stiffness = 0.0;        ///< spring k [N·m/rad] or [N/m]
  double naturalQ = 0.0;         ///< q at which the spring exerts no force [rad] or [m]
  double damping = 0.0;          ///< viscous damper [N·m·s/rad] or [N·s/m]
  double lowerStop = 0.0;        ///< lower compliant stop on q [rad] or [m]
  double upperStop = 0.0;        ///< upper compliant stop on q [rad] or [m]
  double stopStiffness = 0.0;    ///< stop stiffness [N·m/rad] or [N/m]
  double stopDissipation = 0.0;  ///< Hunt–Crossley-like stop dissipation [s/rad] or [s/m]
};

/// A SceneObject with one configuration coordinate q (signed, 0 at rest) on its moving
/// body, whose event magnitude is q, −q or |q| (EventSense).
///
/// Base frame A is the welded base body's frame; referencePoint() is a fixed point of A.
/// A subclass builds its bodies in addTo() and hands them to attach(); everything else
/// the interface asks for is answered here.
class OneCoordinateObject : public SceneObject {
 public:
  /// q = 0, q̇ = 0.
  void resetState(SimTK::State& state) const override;
  /// q, −q or |q| by EventSense [rad] or [m].
  double displacement(const SimTK::State& state) const override;
  /// Time derivative of displacement() [rad/s] or [m/s].
  double displacementRate(const SimTK::State& state) const override;
  /// The mobilizer coordinate q [rad] or [m].
  double coordinate(const SimTK::State& state) const override;
  /// q = `q`, q̇ = 0.
  void setCoordinate(SimTK::State& state, double q) const override;
  /// {base, moving body}; empty before addTo.
  std::vector<SimTK::MobilizedBodyIndex> bodies() const override;
  /// The fixed point p_AR of the base frame, in Ground [m].
  SimTK::Vec3 referencePoint(const SimTK::State& state) const override;
  /// The body on the one-coordinate mobilizer; invalid before addTo.
  SimTK::MobilizedBodyIndex movingBody() const override;

  /// Name, event and parameters for printing.
  ObjectDescription describe() const;

 protected:
  /// `typeName` names the class in error messages ("Lever").
  OneCoordinateObject(std::string typeName, EventSense sense);

  /// @throws std::logic_error if addTo already ran.
  void requireNotAdded() const;
  /// Welds `body` (the base) to Ground with its frame A at the placement (x, y, 0), axes
  /// along W.
  static SimTK::MobilizedBody::Weld weldToTable(SimTK::SimbodyMatterSubsystem& matter,
                                                const TablePlacement& at,
                                                const SimTK::Body& body);
  /// @throws std::logic_error if addTo has not run.
  void requireAdded() const;
  /// Records the welded `base` and the `moving` body (one q, one u) and adds the spring,
  /// the damper and the stops on q to `forces`, in that order. `p_AR` [m], in the base
  /// frame A, is the referencePoint().
  void attach(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& base,
              const SimTK::MobilizedBody& moving, const CoordinateSpring& spring,
              const SimTK::Vec3& p_AR);

  /// The object's documented parameters, in printing order.
  virtual std::vector<ObjectParameter> describeParameters() const = 0;

 private:
  /// +1 or −1: turns q and q̇ toward the event at coordinate q (EventSense).
  double calcEventSign(double q) const;

  std::string typeName_;
  EventSense sense_;
  SimTK::MobilizedBody base_;    ///< valid after addTo
  SimTK::MobilizedBody moving_;  ///< valid after addTo
  SimTK::Vec3 p_AR_{0};
};

}  // namespace causact
