// The door: a panel on a vertical hinge with a closing spring; it affords Open
// (paper §2.1, Fig. 2).
#pragma once

#include "objects/contact_mesh.h"
#include "objects/one_coordinate_object.h"

namespace causact {

/// Dimensions and compliance of the door.
struct DoorParams {
  double panelWidth = 0.12;      ///< along W y [m]
  double panelHeight = 0.14;     ///< [m]
  double panelThickness = 0.01;  ///< along W x; the face toward the agent has normal −x [m]
  double bottomGap = 0.005;      ///< panel clearance above the table [m]
  double postSide = 0.015;       ///< square cross-section of the frame posts [m]
  double postHeight = 0.16;      ///< [m]
  double density = 700.0;        ///< hardwood [kg/m³]; panel mass ≈ 0.118 kg
  /// Closing spring about the hinge [N·m/rad]: a force F pushed at the free edge
  /// opens it F·w/k, i.e. 1.5 N ≈ 21°, 3 N ≈ 41°. Gravity exerts no hinge torque.
  double stiffness = 0.5;
  double damping = 0.007;  ///< hinge damper [N·m·s/rad] (damping ratio ≈ 0.2)
  double openStop = 100.0 * SimTK::Pi / 180.0;  ///< fully open [rad]; closed stop at 0
  double stopStiffness = 20.0;                   ///< [N·m/rad]
  double stopDissipation = 1.0;                  ///< Hunt–Crossley-like [s/rad]
  ContactMeshParams contact;
};

/// A vertical panel on a Pin hinge (axis W z) at its +y edge, with a fixed frame.
///
/// Frame body A (welded): origin at the placement (x, y, 0) = the centre of the
/// panel's footprint at rest, axes aligned with W; it carries the hinge post (+y
/// side). The hinge's closed stop at φ = 0 keeps the door from opening toward the
/// agent; no latch post covers the free edge, the part a push opens most easily.
/// Panel frame P: origin on the hinge axis at the panel's bottom, (0, w/2, gap) in
/// A, aligned with A when closed; the panel spans y ∈ [−w, 0] in P. The hinge
/// angle φ turns about +z: φ > 0 swings the free edge forward (+x), so pushing
/// the panel forward opens it. displacement() = φ [rad]: ≥ 0 but for the compliant
/// closed stop's give while something pulls the panel toward the agent.
class Door : public OneCoordinateObject {
 public:
  explicit Door(const DoorParams& params = {});

  std::string name() const override { return "door"; }
  std::optional<ObjectEvent> affordedEvent() const override { return ObjectEvent::Open; }
  /// Adds the frame (base) and the panel (moving body, q = φ) with the spring, the damper
  /// and the stops at 0 (closed, no preload) and openStop. referencePoint() is the centre
  /// of the closed panel, (x, y, gap + h/2) in Ground [m].
  void addTo(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
             const TablePlacement& at, const ObjectContext& ctx) override;

  const DoorParams& params() const { return params_; }

 private:
  std::vector<ObjectParameter> describeParameters() const override;
  DoorParams params_;
};

}  // namespace causact
