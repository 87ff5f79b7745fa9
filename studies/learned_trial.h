// A recorded trial (a `causact trial` directory, or one the studies write) read back as the
// optimal-trajectory baselines need it, and what an optimal movement must match of it: start at
// the rest posture at rest; end where the trial first touched its object, at the same time;
// pass through the postures where its perturbation phases switched before that; and, for
// strikes (slap, punch) and actions on objects with an event (causative), arrive with the same
// palm velocity, so that the optimal movement makes the same contact.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "control/optimal/optimal_movement.h"
#include "control/trial.h"

namespace causact {

/// What the baselines read of a recorded trial.
struct LearnedTrial {
  std::string dir;
  TrialSpec spec;                    ///< object, placement, duration, sampling, integrator, PID
  std::vector<double> t;             ///< sample times [s]
  std::vector<ArmAngles> q, u;       ///< arm angles [rad] and rates [rad/s] per sample
  std::vector<ArmAngles> torque;     ///< the PID's applied torque per sample [N·m]
  std::vector<std::array<double, 3>> hand;  ///< palm centre per sample, W [m]
  double firstContact = -1;          ///< [s], −1 if none
  std::vector<double> switchTimes;   ///< perturbation phase ends [s]
  std::vector<ArmAngles> switchAngles;
  std::string tactileClass;          ///< the trial's tactile outcome
  std::optional<std::string> event;  ///< its event, if any
};

/// The trial `spec` recorded as `record` (`dir` names it in messages).
LearnedTrial learnedTrialOf(const TrialSpec& spec, const TrialRecord& record, std::string dir);

/// Reads DIR/trial.json and DIR/timeseries.csv.
/// @throws BadInput naming the file and what is missing or malformed.
LearnedTrial readLearnedTrial(const std::string& dir);

/// Whether to match the palm velocity at contact.
enum class VelocityMatch { Auto, Yes, No };

/// The movement an optimal baseline of `trial` must make, and why.
struct TrialMatch {
  optimal::MovementTarget target;
  int contactSample = 0;             ///< the sample of first contact
  bool velocityMatched = false;
  std::vector<std::string> notes;    ///< e.g. a posture clamped into the joint range
};

/// Auto matches the velocity for slap and punch outcomes and for objects with an event.
/// Postures outside the joint ranges (the compliant stops let the arm past them) are clamped
/// into them, with a note.
/// @throws BadInput if the trial has no contact to match.
TrialMatch matchLearnedTrial(const LearnedTrial& trial, const optimal::RigidArmModel& model,
                             VelocityMatch velocity = VelocityMatch::Auto);

/// Whether `replay` gives the learned trial's outcome: its event if it made one, else its
/// tactile class (a replay of an optimal movement matched to it).
bool givesLearnedOutcome(const LearnedTrial& trial, const TrialRecord& replay);

/// The trial's ∫Σ τ² dt over samples 0…last (trapezoid rule) and ∫Σ τ̇² dt (τ̇ by differences
/// between samples) of its PID torque [N²·m²·s], [N²·m²/s].
std::pair<double, double> calcLearnedCosts(const LearnedTrial& trial, int last);

}  // namespace causact
