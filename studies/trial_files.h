// Writing a trial: the time-series CSV and the outcome JSON (docs/outputs.md, "trial --out DIR").
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/trial.h"

namespace causact {

/// The spec as JSON (everything needed to re-run the trial).
nlohmann::json trialSpecJson(const TrialSpec& spec);
/// The outcome as JSON.
nlohmann::json trialOutcomeJson(const TrialOutcome& outcome);
/// An integration's counters; a count the integrator does not report is null.
nlohmann::json integratorCountersJson(const IntegratorCounters& counters);

/// Time series, one row per sample: t, phase, q1..3, u1..3, goal1..3,
/// tau_pid1..3, tau_gravity1..3, tau_coriolis1..3, hand_x/y/z (palm centre, W),
/// object_hx/hy/hz (the object's reference point in the hand frame H),
/// wrist_flexion, wrist_deviation, <digit>_base and <digit>_distal for each digit of
/// `hand`, one force column per skin region from any contact (force_<region>),
/// object_displacement (the event's magnitude), object_q (the object's signed
/// mobilizer coordinate, SceneObject::coordinate: what poses it), then one per region from the target object alone
/// (object_force_<region>: what the tactile classes read; table contacts show in
/// force_<region> only).
/// Lengths in m, angles in rad, torques in N·m, forces in N.
void writeTrialCsv(std::ostream& out, const TrialRecord& record, const HandParameters& hand);
/// The time series' hand-angle columns, in TrialSample::handAngles order: wrist_flexion,
/// wrist_deviation, then <digit>_base and <digit>_distal for each digit of `hand`.
std::vector<std::string> handAngleColumns(const HandParameters& hand);

/// Writes `dir`/timeseries.csv and `dir`/trial.json (spec, outcome, version).
/// `dir` must not exist yet or be empty; files appear only when complete.
/// @throws BadInput if `dir` holds files already.
void writeTrialDirectory(const std::string& dir, const TrialSpec& spec, const TrialRecord& record);

}  // namespace causact
