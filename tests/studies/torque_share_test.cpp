// The velocity-dependent torque's share of the PID's, against impulses integrated by hand,
// and on a real reach: larger for a fast swing than for a slow one.
#include "studies/torque_share.h"

#include <gtest/gtest.h>

#include <cmath>

namespace causact {
namespace {

TEST(VelocityTorqueShare, IsTheRatioOfTheTorqueImpulses) {
  TrialRecord r;
  EXPECT_EQ(calcVelocityTorqueShare(r), 0.0);
  // τ_PID = (2, −1, 0) throughout: impulse 3 N·m·s over 1 s; τ_C ramps 0 → 3 on joint 1 and
  // is −1 on joint 3: impulse 1.5 + 1 = 2.5 N·m·s (trapezoids are exact on ramps)
  for (int i = 0; i <= 10; ++i) {
    TrialSample s;
    s.t = 0.1 * i;
    s.torques.pid = {2.0, -1.0, 0.0};
    s.torques.coriolis = {0.3 * i, 0.0, -1.0};
    r.samples.push_back(s);
  }
  EXPECT_NEAR(calcVelocityTorqueShare(r), 2.5 / 3.0, 1e-12);
  for (TrialSample& s : r.samples) s.torques.pid = {0, 0, 0};
  EXPECT_EQ(calcVelocityTorqueShare(r), 0.0);  // no PID effort
}

TEST(VelocityTorqueShare, GrowsWithTheSpeedOfTheMovement) {
  TrialSpec spec;
  spec.object = "none";
  spec.schedule.goal = {0.4, 1.2, 1.3};
  spec.duration = 1.0;
  spec.pid.setPointOmega = 3.0;  // a slow swing
  const double slow = calcVelocityTorqueShare(runTrial(spec));
  spec.pid.setPointOmega = 12.0;  // a fast one
  const double fast = calcVelocityTorqueShare(runTrial(spec));
  EXPECT_GT(slow, 0.0);
  EXPECT_GT(fast, 1.5 * slow);
}

}  // namespace
}  // namespace causact
