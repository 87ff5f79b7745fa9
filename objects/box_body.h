// A rigid body made of one solid box: the building block of the articulated objects.
#pragma once

#include <Simbody.h>

#include "objects/contact_mesh.h"
#include "objects/scene_object.h"

namespace causact {

/// A rigid body holding one solid box of density `density` [kg/m³] and half dimensions
/// `halfDims` [m], centred at `p_BC` in body frame B [m] with axes along B's: its mass
/// properties (inertia about B's origin), a brick decoration of colour `colour` (RGB in
/// [0, 1]) and its contact surface in ctx's contact model.
SimTK::Body::Rigid makeBoxBody(double density, const SimTK::Vec3& halfDims,
                               const SimTK::Vec3& p_BC, const SimTK::Vec3& colour,
                               const ContactMeshParams& contact, const ObjectContext& ctx);

}  // namespace causact
