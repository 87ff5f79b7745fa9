#include "biomech/taxel_sensor.h"

#include <algorithm>

namespace causact {

using namespace SimTK;

TaxelSensor::TaxelSensor(const ArmHand& body, const BodyContactSource& source)
    : body_(body), source_(source) {}

TactileFrame TaxelSensor::frameFrom(double t, const std::vector<SphereContact>& contacts,
                                    const std::vector<MobilizedBodyIndex>* touching) const {
  const TaxelLayout& layout = body_.taxels();
  TactileFrame frame;
  frame.t = t;
  frame.taxelForce.assign(layout.taxels.size(), 0.0);
  frame.regionForce.assign(layout.regions.size(), 0.0);
  frame.regionPush.assign(layout.regions.size(), {0.0, 0.0, 0.0});
  for (const SphereContact& c : contacts) {
    const int taxel = body_.surfaces()[c.surface].taxel;
    if (taxel < 0) continue;
    if (touching && std::find(touching->begin(), touching->end(), c.other) == touching->end())
      continue;
    // Outward normal of the sphere at the contact; the compressive force
    // points inward, against it.
    const Vec3 r = c.point - c.centre;
    const double len = r.norm();
    frame.taxelForce[taxel] += len > 0 ? std::max(0.0, -dot(c.force, r) / len) : c.force.norm();
    const int region = layout.taxels[taxel].region;
    for (int i = 0; i < 3; ++i) frame.regionPush[region][i] += c.force[i];
  }
  for (std::size_t i = 0; i < layout.taxels.size(); ++i) {
    if (frame.taxelForce[i] < layout.taxels[i].threshold) frame.taxelForce[i] = 0.0;
    frame.regionForce[layout.taxels[i].region] += frame.taxelForce[i];
  }
  return frame;
}

TactileFrame TaxelSensor::read(const State& state,
                               const std::vector<MobilizedBodyIndex>* touching) const {
  return frameFrom(state.getTime(), source_.contacts(state), touching);
}

std::pair<TactileFrame, TactileFrame> TaxelSensor::readAllAndTouching(
    const State& state, const std::vector<MobilizedBodyIndex>& touching) const {
  const std::vector<SphereContact> contacts = source_.contacts(state);
  return {frameFrom(state.getTime(), contacts, nullptr),
          frameFrom(state.getTime(), contacts, &touching)};
}

}  // namespace causact
