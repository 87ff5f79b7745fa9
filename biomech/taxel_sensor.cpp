#include "biomech/taxel_sensor.h"

#include <algorithm>

namespace causact {

using namespace SimTK;

TaxelSensor::TaxelSensor(const ArmHand& body, const ContactTrackerSubsystem& tracker,
                         const CompliantContactSubsystem& contact)
    : body_(body), tracker_(tracker), contact_(contact) {
  surfaceOf_.assign(tracker.getNumSurfaces(), -1);
  const auto& surfaces = body.surfaces();
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const ContactSurfaceIndex cx =
        tracker.getContactSurfaceIndex(surfaces[i].body, surfaces[i].ordinal);
    surfaceOf_.at(cx) = static_cast<int>(i);
    surfaceIndex_.push_back(cx);
  }
}

std::vector<TaxelSensor::Hit> TaxelSensor::collect(const State& state) const {
  std::vector<Hit> hits;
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
      const Vec3 centre_W = tracker_.getMobilizedBody(cx).getBodyTransform(state) *
                            tracker_.getContactSurfaceTransform(cx).p();
      const Vec3 r = f.getContactPoint() - centre_W;
      const double len = r.norm();
      // Outward normal of the sphere at the contact; the compressive force
      // points inward, against it.
      const double normal = len > 0 ? std::max(0.0, -dot(F, r) / len) : F.norm();
      hits.push_back({s, other, F, normal});
    }
  }
  return hits;
}

TactileFrame TaxelSensor::frameFrom(double t, const std::vector<Hit>& hits,
                                    const std::vector<MobilizedBodyIndex>* touching) const {
  const TaxelLayout& layout = body_.taxels();
  TactileFrame frame;
  frame.t = t;
  frame.taxelForce.assign(layout.taxels.size(), 0.0);
  frame.regionForce.assign(layout.regions.size(), 0.0);
  frame.regionPush.assign(layout.regions.size(), {0.0, 0.0, 0.0});
  for (const Hit& h : hits) {
    const int taxel = body_.surfaces()[h.surface].taxel;
    if (taxel < 0) continue;
    if (touching && std::find(touching->begin(), touching->end(), h.other) == touching->end())
      continue;
    frame.taxelForce[taxel] += h.normal;
    const int region = layout.taxels[taxel].region;
    for (int i = 0; i < 3; ++i) frame.regionPush[region][i] += h.force_W[i];
  }
  for (std::size_t i = 0; i < layout.taxels.size(); ++i) {
    if (frame.taxelForce[i] < layout.taxels[i].threshold) frame.taxelForce[i] = 0.0;
    frame.regionForce[layout.taxels[i].region] += frame.taxelForce[i];
  }
  return frame;
}

TactileFrame TaxelSensor::read(const State& state,
                               const std::vector<MobilizedBodyIndex>* touching) const {
  return frameFrom(state.getTime(), collect(state), touching);
}

std::pair<TactileFrame, TactileFrame> TaxelSensor::readAllAndTouching(
    const State& state, const std::vector<MobilizedBodyIndex>& touching) const {
  const std::vector<Hit> hits = collect(state);
  return {frameFrom(state.getTime(), hits, nullptr), frameFrom(state.getTime(), hits, &touching)};
}

}  // namespace causact
