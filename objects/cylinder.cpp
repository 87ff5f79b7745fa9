#include "objects/cylinder.h"

#include <stdexcept>

#include "objects/primitive_contact.h"
#include "objects/solid_mass_properties.h"

namespace causact {

Cylinder::Cylinder(const CylinderParams& params) : params_(params) {
  if (params.radius <= 0 || params.height <= 0)
    throw std::invalid_argument("Cylinder: radius and height must be > 0");
}

void Cylinder::addTo(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem&,
                     const TablePlacement& at, const ObjectContext& ctx) {
  if (body_.isInSubsystem()) throw std::logic_error("Cylinder::addTo called twice");
  const double h = 0.5 * params_.height;
  const SimTK::Vec3 p_CO(0, 0, h);  // centre of the cylinder in C
  SimTK::Body::Rigid body(calcCylinderMassProperties(params_.density, params_.radius, h, p_CO));
  // DecorativeCylinder's axis is its y: rotate y onto z
  body.addDecoration(SimTK::Transform(SimTK::Rotation(SimTK::Pi / 2, SimTK::XAxis), p_CO),
                     SimTK::DecorativeCylinder(params_.radius, h)
                         .setColor(SimTK::Vec3(0.25, 0.55, 0.85))
                         .setResolution(3));
  addCylinderContact(body, SimTK::Transform(p_CO), params_.radius, h, params_.contact, ctx);
  body_ = SimTK::MobilizedBody::Weld(matter.updGround(), SimTK::Transform(SimTK::Vec3(at.x, at.y, 0)),
                                     body, SimTK::Transform());
}

std::vector<SimTK::MobilizedBodyIndex> Cylinder::bodies() const {
  if (!body_.isInSubsystem()) return {};
  return {body_.getMobilizedBodyIndex()};
}

SimTK::Vec3 Cylinder::referencePoint(const SimTK::State& state) const {
  if (!body_.isInSubsystem()) throw std::logic_error("Cylinder: not added to a system");
  return body_.getBodyTransform(state) * SimTK::Vec3(0, 0, 0.5 * params_.height);
}

ObjectDescription Cylinder::describe() const {
  return {name(),
          affordedEvent(),
          {{"radius", params_.radius, "m"},
           {"height", params_.height, "m"},
           {"density", params_.density, "kg/m^3"},
           {"contact_max_edge", params_.contact.maxEdge, "m"},
           {"contact_thickness", params_.contact.thickness, "m"}}};
}

}  // namespace causact
