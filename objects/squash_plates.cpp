#include "objects/squash_plates.h"

#include <stdexcept>

#include "objects/box_body.h"

namespace causact {
namespace {
const SimTK::Vec3 kBottomColour(0.35, 0.35, 0.4);
const SimTK::Vec3 kTopColour(0.85, 0.25, 0.25);
}  // namespace

SquashPlates::SquashPlates(const SquashPlatesParams& p)
    : OneCoordinateObject("SquashPlates", EventSense::Decreasing), params_(p) {
  if (p.plateSide <= 0 || p.plateThickness <= 0 || p.restGap <= 0 || p.stiffness <= 0 ||
      p.maxCompression <= 0 || p.maxCompression >= p.restGap || p.maxLift <= 0)
    throw std::invalid_argument(
        "SquashPlates: sizes and stiffness must be > 0, 0 < maxCompression < restGap");
}

double SquashPlates::calcTopPlateMass() const {
  return params_.density * params_.plateSide * params_.plateSide * params_.plateThickness;
}

void SquashPlates::addTo(SimTK::SimbodyMatterSubsystem& matter,
                         SimTK::GeneralForceSubsystem& forces, const TablePlacement& at,
                         const ObjectContext& ctx) {
  using namespace SimTK;
  requireNotAdded();
  const SquashPlatesParams& p = params_;
  const Vec3 plateHalf(p.plateSide / 2, p.plateSide / 2, p.plateThickness / 2);

  // bottom plate on the table
  const Vec3 p_AbottomCentre(0, 0, p.plateThickness / 2);
  const Body::Rigid bottom =
      makeBoxBody(p.density, plateHalf, p_AbottomCentre, kBottomColour, p.contact, ctx);
  MobilizedBody::Weld bottomBody = weldToTable(matter, at, bottom);

  // top plate on a vertical slider; Slider translates along its F/M x: R_y(−90°) maps x onto z
  const Body::Rigid top = makeBoxBody(p.density, plateHalf, Vec3(0), kTopColour, p.contact, ctx);
  const Rotation R_xToZ(-Pi / 2, YAxis);
  const Vec3 p_AtopRest(0, 0, 1.5 * p.plateThickness + p.restGap);
  MobilizedBody::Slider slider(bottomBody, Transform(R_xToZ, p_AtopRest), top,
                               Transform(R_xToZ, Vec3(0)));
  slider.setDefaultLength(0);

  // spring force −k(s − s0) equals the weight m·g at s = 0: s0 = m·g/k; stops at
  // −maxCompression and +maxLift
  const double s0 = calcTopPlateMass() * p.gravity / p.stiffness;
  attach(forces, bottomBody, slider,
         {p.stiffness, s0, p.damping, -p.maxCompression, p.maxLift, p.stopStiffness,
          p.stopDissipation},
         Vec3(0, 0, p.plateThickness + 0.5 * p.restGap));
}

std::vector<ObjectParameter> SquashPlates::describeParameters() const {
  const SquashPlatesParams& p = params_;
  return {{"plate_side", p.plateSide, "m"},
          {"plate_thickness", p.plateThickness, "m"},
          {"rest_gap", p.restGap, "m"},
          {"density", p.density, "kg/m^3"},
          {"top_plate_mass", calcTopPlateMass(), "kg"},
          {"stiffness", p.stiffness, "N/m"},
          {"damping", p.damping, "N*s/m"},
          {"max_compression", p.maxCompression, "m"},
          {"max_lift", p.maxLift, "m"},
          {"stop_stiffness", p.stopStiffness, "N/m"},
          {"stop_dissipation", p.stopDissipation, "s/m"},
          {"gravity", p.gravity, "m/s^2"},
          {"contact_max_edge", p.contact.maxEdge, "m"},
          {"contact_thickness", p.contact.thickness, "m"}};
}

}  // namespace causact
