#include "objects/box_body.h"

#include "objects/primitive_contact.h"
#include "objects/solid_mass_properties.h"

namespace causact {

SimTK::Body::Rigid makeBoxBody(double density, const SimTK::Vec3& halfDims,
                               const SimTK::Vec3& p_BC, const SimTK::Vec3& colour,
                               const ContactMeshParams& contact, const ObjectContext& ctx) {
  SimTK::Body::Rigid body(calcBoxMassProperties(density, halfDims, p_BC));
  body.addDecoration(SimTK::Transform(p_BC), SimTK::DecorativeBrick(halfDims).setColor(colour));
  addBoxContact(body, SimTK::Transform(p_BC), halfDims, contact, ctx);
  return body;
}

}  // namespace causact
