// Why a trial failed: one mechanism label per failed trial, read from its record (the
// failure study, `causact study failures`). Each label's rule is stated once, here; the
// rules are applied in the order of FailureMechanism, the first that holds names the trial.
#pragma once

#include <optional>
#include <string>

#include "biomech/arm_parameters.h"
#include "biomech/tactile_classifier.h"
#include "control/trial.h"
#include "objects/object_event.h"

namespace causact {

/// A failure's mechanism, in the order the rules are tried.
enum class FailureMechanism {
  /// The integration failed or diverged (TrialOutcome::failure; FailureLabel::detail names
  /// the label, "integrator" or "diverged"): the record ends early.
  IntegratorFailure,
  /// At the last sample some joint is within kJointLimitMargin of an end of its range
  /// (ArmParameters::range) while the active goal lies there or beyond: the stop, not the
  /// goal, decided where the arm ended.
  JointLimit,
  /// Fewer perturbation phases ended than the schedule has perturbations: the last Δ was
  /// never removed (neither distance d nor its posture reached, nor the arm settled).
  PerturbationNeverRemoved,
  /// No contact with the object; at the hand's closest approach to the object's vertical
  /// axis (palm centre, table plane), the offset from the axis, in the target's frame
  /// (radial: from the shoulder's foot, W origin, through the placement; lateral: to its
  /// left), is within kOverRadius of the axis: the hand passed over or beside it closely.
  NoContactOver,
  /// ... mostly radial and toward the body: the hand stopped short of the object.
  NoContactShort,
  /// ... mostly radial and away from the body: the hand went past the object.
  NoContactPast,
  /// ... mostly lateral: the hand went to the object's side.
  NoContactSide,
  /// The hand touched the object but the tactile class is not the one requested
  /// (simple actions; FailureLabel::detail names the class it gave).
  WrongClass,
  /// The hand touched the object but its event did not happen (causative actions).
  ContactWithoutEvent,
  /// The object underwent another event than the one requested (detail names it).
  WrongEvent,
};

/// Joint within this of a range end counts as at the limit [rad].
inline constexpr double kJointLimitMargin = 0.03;
/// Closest approach within this of the object's axis counts as over it [m].
inline constexpr double kOverRadius = 0.04;

/// "integrator-failure", "joint-limit", "perturbation-never-removed", "no-contact-over",
/// "no-contact-short", "no-contact-past", "no-contact-side", "wrong-class",
/// "contact-without-event", "wrong-event".
const char* toString(FailureMechanism m);

/// What a trial was asked to produce: reach, any touch; a simple action, its tactile class;
/// a causative action, its object's event.
struct RequestedOutcome {
  std::optional<TactileClass> tactile;  ///< TactileClass::Touch: any contact will do
  std::optional<ObjectEvent> event;
};

/// Whether `record` produced `requested` (the evaluation's success rule).
bool isSuccess(const TrialRecord& record, const RequestedOutcome& requested);

/// A failed trial's mechanism and, for WrongClass and WrongEvent, what it gave instead (for
/// IntegratorFailure, the trial's failure label).
struct FailureLabel {
  FailureMechanism mechanism = FailureMechanism::IntegratorFailure;
  std::string detail;  ///< the class or event given instead, the failure label; "" otherwise
  /// The closest approach's offset from the object's axis (radial, lateral) [m], and its
  /// time [s]: set for every label, for the study's table.
  double radialOffset = 0, lateralOffset = 0, closestTime = 0;
};

/// The mechanism of a trial that failed `requested`, by the rules above, from `spec` (the
/// placement, the schedule) and `record`. `arm` gives the joint ranges.
/// @throws std::invalid_argument if the record has no samples.
FailureLabel labelFailure(const TrialSpec& spec, const TrialRecord& record,
                          const RequestedOutcome& requested, const ArmParameters& arm = {});

}  // namespace causact
