// How much of the joint torque a trial's velocity-dependent (Coriolis and centrifugal) terms
// amount to: the failure study's test of the paper's claim (§4) that "complex Coriolis
// forces" make trials fail.
#pragma once

#include "control/trial.h"

namespace causact {

/// Σ_j ∫|τ_C,j| dt / Σ_j ∫|τ_PID,j| dt over the record's samples (trapezoidal rule on the
/// sample times; τ_C = TrialSample::torques.coriolis, τ_PID = torques.pid) [1]; 0 for a record
/// with fewer than two samples or no PID effort.
double calcVelocityTorqueShare(const TrialRecord& record);

}  // namespace causact
