#include "objects/lever.h"

#include <stdexcept>

#include "objects/box_body.h"

namespace causact {
namespace {
const SimTK::Vec3 kBaseColour(0.45, 0.45, 0.5);
const SimTK::Vec3 kBarColour(0.95, 0.55, 0.1);
const SimTK::Vec3 kPinColour(0.8, 0.8, 0.8);
}  // namespace

Lever::Lever(const LeverParams& p)
    : OneCoordinateObject("Lever", EventSense::EitherWay), params_(p) {
  if (p.barWidth <= 0 || p.barLength <= 0 || p.baseLength <= 0 || p.baseWidth <= 0 ||
      p.baseHeight <= 0 || p.stiffness <= 0 || p.stopAngle <= 0)
    throw std::invalid_argument("Lever: sizes, stiffness and stop angle must be > 0");
}

void Lever::addTo(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
                  const TablePlacement& at, const ObjectContext& ctx) {
  using namespace SimTK;
  requireNotAdded();
  const LeverParams& p = params_;

  // base block, welded to the table
  const Vec3 baseHalf(p.baseLength / 2, p.baseWidth / 2, p.baseHeight / 2);
  const Vec3 p_AbaseCentre(0, 0, p.baseHeight / 2);
  const Body::Rigid base =
      makeBoxBody(p.density, baseHalf, p_AbaseCentre, kBaseColour, p.contact, ctx);
  MobilizedBody::Weld baseBody = weldToTable(matter, at, base);

  // the bar, its lower end on the pivot
  const Vec3 barHalf(p.barWidth / 2, p.barWidth / 2, p.barLength / 2);
  const Vec3 p_BbarCentre(0, 0, p.barLength / 2);
  Body::Rigid bar = makeBoxBody(p.density, barHalf, p_BbarCentre, kBarColour, p.contact, ctx);
  // pin axle along y (DecorativeCylinder's own axis)
  bar.addDecoration(Transform(), DecorativeCylinder(0.3 * p.barWidth, 0.75 * p.barWidth)
                                     .setColor(kPinColour));
  // Pin turns about its F/M z axis: R_x(-90°) maps z onto W y
  const Rotation R_zToY(-Pi / 2, XAxis);
  MobilizedBody::Pin pin(baseBody, Transform(R_zToY, Vec3(0, 0, p.baseHeight)), bar,
                         Transform(R_zToY, Vec3(0)));
  pin.setDefaultAngle(0);

  // spring, damper and stops on θ: natural angle 0, stops at ±stopAngle
  attach(forces, baseBody, pin,
         {p.stiffness, 0.0, p.damping, -p.stopAngle, p.stopAngle, p.stopStiffness,
          p.stopDissipation},
         Vec3(0, 0, 0.5 * (p.baseHeight + p.barLength)));
}

std::vector<ObjectParameter> Lever::describeParameters() const {
  const LeverParams& p = params_;
  return {{"bar_width", p.barWidth, "m"},
          {"bar_length", p.barLength, "m"},
          {"base_length", p.baseLength, "m"},
          {"base_width", p.baseWidth, "m"},
          {"base_height", p.baseHeight, "m"},
          {"density", p.density, "kg/m^3"},
          {"stiffness", p.stiffness, "N*m/rad"},
          {"damping", p.damping, "N*m*s/rad"},
          {"stop_angle", p.stopAngle, "rad"},
          {"stop_stiffness", p.stopStiffness, "N*m/rad"},
          {"stop_dissipation", p.stopDissipation, "s/rad"},
          {"contact_max_edge", p.contact.maxEdge, "m"},
          {"contact_thickness", p.contact.thickness, "m"}};
}

}  // namespace causact
