// Reads every taxel's normal contact force from the body's contacts.
#pragma once

#include <utility>
#include <vector>

#include <Simbody.h>

#include "biomech/arm_hand.h"
#include "biomech/body_contacts.h"
#include "biomech/tactile_frame.h"

namespace causact {

/// Skin readout bound to one system (paper §2.1, the pressure-sensing pads).
///
/// A taxel's reading is the normal component of the contact force on its
/// sphere, i.e. along the sphere's radius through the contact point [N]. Each
/// region also reports the vector sum of the contact forces on its taxels
/// (frame W), which the tactile classifier uses to check opposition.
class TaxelSensor {
 public:
  /// Reads the contacts `source` computes on `body`'s spheres; both must
  /// outlive the sensor.
  TaxelSensor(const ArmHand& body, const BodyContactSource& source);

  /// Every taxel's normal force and every region's summed force at `state`
  /// (realized to Stage::Velocity or later). Readings below a taxel's
  /// threshold are reported as 0. With `touching` given, only contacts with
  /// those bodies count (e.g. the target object, not the table).
  TactileFrame read(const SimTK::State& state,
                    const std::vector<SimTK::MobilizedBodyIndex>* touching = nullptr) const;

  /// read(state) and read(state, &touching) from one pass over the contacts.
  std::pair<TactileFrame, TactileFrame> readAllAndTouching(
      const SimTK::State& state, const std::vector<SimTK::MobilizedBodyIndex>& touching) const;

  int taxelCount() const { return static_cast<int>(body_.taxels().taxels.size()); }
  int regionCount() const { return static_cast<int>(body_.taxels().regions.size()); }

 private:
  /// The frame of the contacts with bodies in `touching` (all contacts if null).
  TactileFrame frameFrom(double t, const std::vector<SphereContact>& contacts,
                         const std::vector<SimTK::MobilizedBodyIndex>* touching) const;

  const ArmHand& body_;
  const BodyContactSource& source_;
};

}  // namespace causact
