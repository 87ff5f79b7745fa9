// The body's contacts as Simbody's compliant contact subsystem computed them.
#pragma once

#include <vector>

#include <Simbody.h>

#include "biomech/arm_hand.h"
#include "biomech/body_contacts.h"

namespace causact {

/// Contacts on the body's spheres from a CompliantContactSubsystem whose
/// tracker holds them as surfaces (SphereContactTracking::Simbody).
class SimbodyBodyContacts : public BodyContactSource {
 public:
  /// Binds to the body's surfaces; call after system.realizeTopology().
  SimbodyBodyContacts(const ArmHand& body, const SimTK::ContactTrackerSubsystem& tracker,
                      const SimTK::CompliantContactSubsystem& contact);

  std::vector<SphereContact> contacts(const SimTK::State& state) const override;

 private:
  const SimTK::ContactTrackerSubsystem& tracker_;
  const SimTK::CompliantContactSubsystem& contact_;
  std::vector<int> surfaceOf_;  ///< ContactSurfaceIndex → index in body.surfaces(), or −1
  std::vector<SimTK::ContactSurfaceIndex> surfaceIndex_;  ///< per body surface
};

}  // namespace causact
