// The squashable object: two horizontal plates joined by a spring; it affords
// Squash (paper §2.1, Fig. 2).
#pragma once

#include "objects/contact_mesh.h"
#include "objects/one_coordinate_object.h"

namespace causact {

/// Dimensions and compliance of the plates.
struct SquashPlatesParams {
  double plateSide = 0.12;       ///< both plates are square, side along W x and y [m]
  double plateThickness = 0.01;  ///< [m]
  double restGap = 0.08;         ///< gap between the plates at rest, under the top plate's weight [m]
  double density = 700.0;        ///< hardwood [kg/m³]; top plate mass ≈ 0.101 kg
  /// Spring between the plates [N/m]: 3 N on the top plate squashes it 0.02 m.
  double stiffness = 150.0;
  double damping = 1.5;             ///< [N·s/m] (damping ratio ≈ 0.2)
  double maxCompression = 0.06;     ///< compliant stop at this compression from rest [m]
  double maxLift = 0.01;            ///< compliant stop this far above rest [m]
  double stopStiffness = 2.0e4;     ///< [N/m]
  double stopDissipation = 1.0;     ///< Hunt–Crossley-like [s/m]
  double gravity = 9.81;            ///< |g| the spring's preload is sized for [m/s²]
  ContactMeshParams contact;
};

/// A bottom plate welded on the table and a top plate on a vertical Slider.
///
/// Bottom frame A: origin at the placement (x, y, 0), axes aligned with W; the
/// bottom plate spans z ∈ [0, thickness]. Top frame T: origin at the top plate's
/// centre, (0, 0, thickness + restGap + thickness/2) in A at rest, aligned with A.
/// The slider coordinate s is T's height above rest [m] (its F/M x axes are turned
/// onto W z). The spring's natural length restGap + m·g/k makes s = 0 the
/// equilibrium with the top plate's weight. displacement() = compression −s [m].
class SquashPlates : public OneCoordinateObject {
 public:
  explicit SquashPlates(const SquashPlatesParams& params = {});

  std::string name() const override { return "plates"; }
  std::optional<ObjectEvent> affordedEvent() const override { return ObjectEvent::Squash; }
  /// Adds the bottom plate (base) and the top plate (moving body, q = s) with the spring,
  /// the damper and the stops at −maxCompression and +maxLift. referencePoint() is the
  /// centre of the pair at rest, (x, y, (2·thickness + restGap)/2) in Ground [m].
  void addTo(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
             const TablePlacement& at, const ObjectContext& ctx) override;

  /// Mass of the top plate [kg].
  double calcTopPlateMass() const;
  const SquashPlatesParams& params() const { return params_; }

 private:
  std::vector<ObjectParameter> describeParameters() const override;
  SquashPlatesParams params_;
};

}  // namespace causact
