// Mass properties of homogeneous solids, for the objects' rigid bodies.
#pragma once

#include <Simbody.h>

namespace causact {

/// Mass properties of a solid box of density `density` [kg/m³] with half
/// dimensions `halfDims` [m], centred at `p_BC` in body frame B [m].
/// The inertia is returned about B's origin (Simbody's convention, see
/// docs/platform.md): I_B = m·(brick(halfDims) shifted from the centroid).
SimTK::MassProperties calcBoxMassProperties(double density,
                                            const SimTK::Vec3& halfDims,
                                            const SimTK::Vec3& p_BC);

/// Mass properties of a solid cylinder with its axis along B's z, of density
/// `density` [kg/m³], radius `radius` [m] and half length `halfLength` [m],
/// centred at `p_BC` in B [m]; inertia about B's origin.
SimTK::MassProperties calcCylinderMassProperties(double density, double radius,
                                                 double halfLength,
                                                 const SimTK::Vec3& p_BC);

}  // namespace causact
