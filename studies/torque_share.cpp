#include "studies/torque_share.h"

#include <cmath>

namespace causact {

double calcVelocityTorqueShare(const TrialRecord& record) {
  const std::vector<TrialSample>& s = record.samples;
  double coriolis = 0, pid = 0;  // impulses [N·m·s]
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double dt = s[i].t - s[i - 1].t;
    for (int j = 0; j < 3; ++j) {
      coriolis += 0.5 * dt * (std::abs(s[i].torques.coriolis[j]) + std::abs(s[i - 1].torques.coriolis[j]));
      pid += 0.5 * dt * (std::abs(s[i].torques.pid[j]) + std::abs(s[i - 1].torques.pid[j]));
    }
  }
  return pid > 0 ? coriolis / pid : 0.0;
}

}  // namespace causact
