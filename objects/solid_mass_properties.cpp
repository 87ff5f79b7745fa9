#include "objects/solid_mass_properties.h"

#include <stdexcept>

namespace causact {

SimTK::MassProperties calcBoxMassProperties(double density,
                                            const SimTK::Vec3& halfDims,
                                            const SimTK::Vec3& p_BC) {
  if (density <= 0 || halfDims[0] <= 0 || halfDims[1] <= 0 || halfDims[2] <= 0)
    throw std::invalid_argument("calcBoxMassProperties: non-positive size or density");
  // m = ρ·(2a)(2b)(2c); unit inertia about the centroid (b²+c²)/3 etc.
  const double mass = density * 8.0 * halfDims[0] * halfDims[1] * halfDims[2];
  const SimTK::UnitInertia G_BC = SimTK::UnitInertia::brick(halfDims);
  return SimTK::MassProperties(mass, p_BC, G_BC.shiftFromCentroid(p_BC));
}

SimTK::MassProperties calcCylinderMassProperties(double density, double radius,
                                                 double halfLength,
                                                 const SimTK::Vec3& p_BC) {
  if (density <= 0 || radius <= 0 || halfLength <= 0)
    throw std::invalid_argument("calcCylinderMassProperties: non-positive size or density");
  // m = ρ·π r²·2h; unit inertia about the centroid: r²/2 axial, (3r²+4h²)/12 transverse.
  const double mass = density * SimTK::Pi * radius * radius * 2.0 * halfLength;
  const SimTK::UnitInertia G_BC = SimTK::UnitInertia::cylinderAlongZ(radius, halfLength);
  return SimTK::MassProperties(mass, p_BC, G_BC.shiftFromCentroid(p_BC));
}

}  // namespace causact
