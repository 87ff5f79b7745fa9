#include "biomech/simbody_body_contacts.h"

#include <stdexcept>

namespace causact {

using namespace SimTK;

SimbodyBodyContacts::SimbodyBodyContacts(const ArmHand& body, const ContactTrackerSubsystem& tracker,
                                         const CompliantContactSubsystem& contact)
    : tracker_(tracker), contact_(contact) {
  surfaceOf_.assign(tracker.getNumSurfaces(), -1);
  const auto& surfaces = body.surfaces();
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    if (surfaces[i].ordinal < 0)
      throw std::invalid_argument("SimbodyBodyContacts: the body's spheres are not Simbody surfaces");
    const ContactSurfaceIndex cx =
        tracker.getContactSurfaceIndex(surfaces[i].body, surfaces[i].ordinal);
    surfaceOf_.at(cx) = static_cast<int>(i);
    surfaceIndex_.push_back(cx);
  }
}

std::vector<SphereContact> SimbodyBodyContacts::contacts(const State& state) const {
  std::vector<SphereContact> out;
  const ContactSnapshot& active = tracker_.getActiveContacts(state);
  const int n = contact_.getNumContactForces(state);
  for (int k = 0; k < n; ++k) {
    const ContactForce& f = contact_.getContactForce(state, k);
    const Contact& c = active.getContactById(f.getContactId());
    const int s1 = surfaceOf_[c.getSurface1()];
    const int s2 = surfaceOf_[c.getSurface2()];
    if (s1 < 0 && s2 < 0) continue;
    const MobilizedBodyIndex b1 = tracker_.getMobilizedBody(c.getSurface1()).getMobilizedBodyIndex();
    const MobilizedBodyIndex b2 = tracker_.getMobilizedBody(c.getSurface2()).getMobilizedBodyIndex();
    // Force on each of our surfaces: surface 2 gets +F, surface 1 gets −F.
    const Vec3 F2 = f.getForceOnSurface2()[1];
    const struct { int s; Vec3 F; MobilizedBodyIndex other; } sides[2] = {{s1, -F2, b2},
                                                                          {s2, F2, b1}};
    for (const auto& [s, F, other] : sides) {
      if (s < 0) continue;
      const ContactSurfaceIndex cx = surfaceIndex_[s];
      const Vec3 centre = tracker_.getMobilizedBody(cx).getBodyTransform(state) *
                          tracker_.getContactSurfaceTransform(cx).p();
      out.push_back({s, other, centre, f.getContactPoint(), F});
    }
  }
  return out;
}

}  // namespace causact
