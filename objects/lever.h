// The lever: a bar on a pivot with a restoring spring; it affords Bend
// (paper §2.1, Fig. 2).
#pragma once

#include "objects/contact_mesh.h"
#include "objects/one_coordinate_object.h"

namespace causact {

/// Dimensions and compliance of the lever.
struct LeverParams {
  double barWidth = 0.02;    ///< square cross-section side of the bar [m]
  double barLength = 0.16;   ///< pivot to tip [m]
  double baseLength = 0.05;  ///< fixed base block along W x [m]
  double baseWidth = 0.04;   ///< fixed base block along W y [m]
  double baseHeight = 0.02;  ///< base block height; the pivot is on its top [m]
  double density = 700.0;    ///< hardwood [kg/m³]; bar mass ρ·w²·L ≈ 0.045 kg
  /// Restoring spring about the pivot [N·m/rad]: 5 N at the tip (0.8 N·m) bends it
  /// ≈ 30°; it dominates the bar's toppling torque m·g·L/2 ≈ 0.035 N·m/rad.
  double stiffness = 1.5;
  /// Viscous damper about the pivot [N·m·s/rad] (damping ratio ≈ 0.2).
  double damping = 0.01;
  double stopAngle = 70.0 * SimTK::Pi / 180.0;  ///< compliant stops at ±stopAngle [rad]
  double stopStiffness = 30.0;                   ///< [N·m/rad]
  double stopDissipation = 1.0;                  ///< Hunt–Crossley-like [s/rad]
  ContactMeshParams contact;
};

/// A vertical bar on a Pin whose axis is W y, on a base block welded to the table.
///
/// Base frame A: origin at the placement (x, y, 0), axes aligned with W.
/// Bar frame B: origin on the pivot at the bar's lower end, (0, 0, baseHeight) in A,
/// B aligned with A at rest, the bar along B's +z. The pin angle θ is a rotation
/// about W +y: θ > 0 moves the tip forward (+x). displacement() = |θ| [rad]:
/// bending either way is the event.
class Lever : public OneCoordinateObject {
 public:
  explicit Lever(const LeverParams& params = {});

  std::string name() const override { return "lever"; }
  std::optional<ObjectEvent> affordedEvent() const override { return ObjectEvent::Bend; }
  /// Adds the base block (base) and the bar (moving body, q = θ) with the spring, the
  /// damper and the stops at ±stopAngle. referencePoint() is the centre of the bounding
  /// box of base and bar at rest, (x, y, (baseHeight + barLength)/2) in Ground [m].
  void addTo(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
             const TablePlacement& at, const ObjectContext& ctx) override;

  /// Signed pin angle θ [rad] (positive: tip forward, +x).
  double calcAngle(const SimTK::State& state) const { return coordinate(state); }
  const LeverParams& params() const { return params_; }

 private:
  std::vector<ObjectParameter> describeParameters() const override;
  LeverParams params_;
};

}  // namespace causact
