#include "objects/door.h"

#include <stdexcept>

#include "objects/box_body.h"

namespace causact {
namespace {
const SimTK::Vec3 kPanelColour(0.72, 0.47, 0.26);
const SimTK::Vec3 kPostColour(0.4, 0.28, 0.18);
const double kPostGap = 0.002;  // hinge post clearance from the panel's edge [m]
}  // namespace

Door::Door(const DoorParams& p)
    : OneCoordinateObject("Door", EventSense::Increasing), params_(p) {
  if (p.panelWidth <= 0 || p.panelHeight <= 0 || p.panelThickness <= 0 || p.postSide <= 0 ||
      p.postHeight <= 0 || p.stiffness <= 0 || p.openStop <= 0 || p.bottomGap < 0)
    throw std::invalid_argument("Door: sizes, stiffness and stop angle must be > 0");
}

void Door::addTo(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
                 const TablePlacement& at, const ObjectContext& ctx) {
  using namespace SimTK;
  requireNotAdded();
  const DoorParams& p = params_;
  const double w = p.panelWidth, t = p.panelThickness;

  // frame: the hinge post beside the +y edge. The closed stop is the hinge's own
  // (the stops attached below), so the free edge is open to a push from the front.
  const Vec3 postHalf(p.postSide / 2, p.postSide / 2, p.postHeight / 2);
  const Vec3 p_Ahinge(0, w / 2 + kPostGap + p.postSide / 2, p.postHeight / 2);
  const Body::Rigid frame = makeBoxBody(p.density, postHalf, p_Ahinge, kPostColour, p.contact, ctx);
  MobilizedBody::Weld frameBody = weldToTable(matter, at, frame);

  // the panel, hinged on its +y edge; Pin turns about z, already W z
  const Vec3 panelHalf(t / 2, w / 2, p.panelHeight / 2);
  const Vec3 p_PpanelCentre(0, -w / 2, p.panelHeight / 2);
  Body::Rigid panel =
      makeBoxBody(p.density, panelHalf, p_PpanelCentre, kPanelColour, p.contact, ctx);
  // a handle strip on the front face (−x) near the free edge, for looks only
  panel.addDecoration(Transform(Vec3(-t / 2 - 0.002, -0.85 * w, p.panelHeight / 2)),
                      DecorativeBrick(Vec3(0.002, 0.004, 0.02)).setColor(kPostColour));
  MobilizedBody::Pin hinge(frameBody, Transform(Vec3(0, w / 2, p.bottomGap)), panel, Transform());
  hinge.setDefaultAngle(0);

  // spring, damper and stops on φ: natural angle 0, stops at 0 (closed) and openStop
  attach(forces, frameBody, hinge,
         {p.stiffness, 0.0, p.damping, 0.0, p.openStop, p.stopStiffness, p.stopDissipation},
         Vec3(0, 0, p.bottomGap + 0.5 * p.panelHeight));
}

std::vector<ObjectParameter> Door::describeParameters() const {
  const DoorParams& p = params_;
  return {{"panel_width", p.panelWidth, "m"},
          {"panel_height", p.panelHeight, "m"},
          {"panel_thickness", p.panelThickness, "m"},
          {"bottom_gap", p.bottomGap, "m"},
          {"post_side", p.postSide, "m"},
          {"post_height", p.postHeight, "m"},
          {"density", p.density, "kg/m^3"},
          {"stiffness", p.stiffness, "N*m/rad"},
          {"damping", p.damping, "N*m*s/rad"},
          {"open_stop", p.openStop, "rad"},
          {"stop_stiffness", p.stopStiffness, "N*m/rad"},
          {"stop_dissipation", p.stopDissipation, "s/rad"},
          {"contact_max_edge", p.contact.maxEdge, "m"},
          {"contact_thickness", p.contact.thickness, "m"}};
}

}  // namespace causact
