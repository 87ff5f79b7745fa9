#include "studies/failure_mechanism.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace causact {

const char* toString(FailureMechanism m) {
  switch (m) {
    case FailureMechanism::IntegratorFailure: return "integrator-failure";
    case FailureMechanism::JointLimit: return "joint-limit";
    case FailureMechanism::PerturbationNeverRemoved: return "perturbation-never-removed";
    case FailureMechanism::NoContactOver: return "no-contact-over";
    case FailureMechanism::NoContactShort: return "no-contact-short";
    case FailureMechanism::NoContactPast: return "no-contact-past";
    case FailureMechanism::NoContactSide: return "no-contact-side";
    case FailureMechanism::WrongClass: return "wrong-class";
    case FailureMechanism::ContactWithoutEvent: return "contact-without-event";
    case FailureMechanism::WrongEvent: return "wrong-event";
  }
  return "?";
}

namespace {

bool touched(const TrialRecord& r) { return r.outcome.firstContactTime >= 0; }

/// Whether the last sample holds some joint at an end of its range with the goal there or
/// beyond (FailureMechanism::JointLimit).
bool heldAtJointLimit(const TrialSample& last, const ArmParameters& arm) {
  for (int j = 0; j < 3; ++j) {
    const JointRange& r = arm.range[j];
    const double q = last.q[j], g = last.goal[j];
    if (q < r.low + kJointLimitMargin && g <= r.low + kJointLimitMargin) return true;
    if (q > r.high - kJointLimitMargin && g >= r.high - kJointLimitMargin) return true;
  }
  return false;
}

}  // namespace

bool isSuccess(const TrialRecord& record, const RequestedOutcome& requested) {
  const TrialOutcome& o = record.outcome;
  if (!o.failure.empty()) return false;
  if (requested.event) return o.event.event == requested.event;
  if (requested.tactile == TactileClass::Touch) return touched(record);
  return requested.tactile && o.tactile.winner == *requested.tactile;
}

FailureLabel labelFailure(const TrialSpec& spec, const TrialRecord& record,
                          const RequestedOutcome& requested, const ArmParameters& arm) {
  if (record.samples.empty()) throw std::invalid_argument("failure label: the record has no samples");
  FailureLabel label;
  // the closest approach of the palm centre to the object's vertical axis, in the target's
  // frame: radial from the W origin (below the shoulder) through the placement, lateral to
  // its left (z × radial)
  const double px = spec.at.x, py = spec.at.y, reach = std::hypot(px, py);
  const double rx = reach > 0 ? px / reach : 1.0, ry = reach > 0 ? py / reach : 0.0;
  double closest = std::numeric_limits<double>::infinity();
  for (const TrialSample& s : record.samples) {
    const double dx = s.hand[0] - px, dy = s.hand[1] - py;
    const double d = std::hypot(dx, dy);
    if (d < closest) {
      closest = d;
      label.radialOffset = dx * rx + dy * ry;
      label.lateralOffset = -dx * ry + dy * rx;
      label.closestTime = s.t;
    }
  }
  const TrialOutcome& o = record.outcome;
  auto is = [&](FailureMechanism m) {
    label.mechanism = m;
    return label;
  };
  if (!o.failure.empty()) {
    label.detail = o.failure;
    return is(FailureMechanism::IntegratorFailure);
  }
  if (heldAtJointLimit(record.samples.back(), arm)) return is(FailureMechanism::JointLimit);
  if (o.switchTimes.size() < spec.schedule.perturbations.size())
    return is(FailureMechanism::PerturbationNeverRemoved);
  if (!touched(record)) {
    if (closest < kOverRadius) return is(FailureMechanism::NoContactOver);
    if (std::abs(label.lateralOffset) > std::abs(label.radialOffset))
      return is(FailureMechanism::NoContactSide);
    return is(label.radialOffset < 0 ? FailureMechanism::NoContactShort
                                     : FailureMechanism::NoContactPast);
  }
  if (requested.event) {
    if (!o.event.event) return is(FailureMechanism::ContactWithoutEvent);
    label.detail = toString(*o.event.event);
    return is(FailureMechanism::WrongEvent);
  }
  label.detail = toString(o.tactile.winner);
  return is(FailureMechanism::WrongClass);
}

}  // namespace causact
