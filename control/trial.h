// One closed-loop trial: its inputs, its recorded time series and its outcome.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "biomech/tactile_classifier.h"
#include "control/arm_command.h"
#include "control/feedforward.h"
#include "control/joint_torques.h"
#include "control/loop_integrator.h"
#include "control/perturbation_schedule.h"
#include "control/pid_controller.h"
#include "control/world.h"
#include "objects/action_recognition.h"

namespace causact {

/// Everything that determines a trial; re-running the same spec gives
/// bit-identical results.
struct TrialSpec {
  std::string object = "cylinder";  ///< catalog name, or "none"
  TablePlacement at{0.35, 0.0};     ///< object placement [m]
  PerturbationSchedule schedule;    ///< goal, perturbations, switching rules
  double duration = 2.0;            ///< maximum trial length [s]
  /// Recording interval [s]: 200 Hz resolves the briefest tactile episodes
  /// (slaps last ≥ 20 ms) while keeping recording well below integration cost.
  double sampleInterval = 0.005;
  /// Ends the trial at the first sample whose touch score is 1, the most it can be: the best
  /// touch (score, sample, posture) and first contact are then those of the full-length trial,
  /// but rich classes and events are not watched to the end. For reach trials (Algorithm 1
  /// uses the touch alone); off by default.
  bool stopAtFullTouch = false;
  IntegratorSettings integrator;
  PidGains pid;
  /// Model-based torque added to the PID's command (feedforward.h): none for the learner's
  /// trials; the failure study re-runs failed trials with each of the others.
  FeedforwardKind feedforward = FeedforwardKind::None;
  /// A command added to the PID's instead of a feed-forward (arm_command.h): replays of
  /// planned movements. Shared, immutable; trial.json records its describe().
  std::shared_ptr<const ArmCommand> command;
  WorldParameters world;
  TactileParameters tactile;
  ActionRecognitionParams recognition;
};

/// The world at one recorded instant.
struct TrialSample {
  double t = 0;                       ///< [s]
  int phase = 0;                      ///< perturbation phase (PerturbationSchedule)
  ArmAngles q{}, u{};                 ///< arm angles [rad] and rates [rad/s]
  ArmAngles goal{};                   ///< active goal [rad]
  /// What the PID tracks [rad]: the first goal through the set-point filter, each later goal
  /// itself (PidGains::setPointOmega).
  ArmAngles setPoint{};
  JointTorques torques;               ///< [N·m]
  std::array<double, 3> hand{};       ///< palm centre, W [m]
  /// The object's reference point in the hand frame H (palm; HandParameters), 0 if no object [m].
  std::array<double, 3> objectInHand{};
  /// The passive hand: wrist flexion and deviation, then each digit's base and distal
  /// flexion in HandParameters::digits order [rad].
  std::vector<double> handAngles;
  std::vector<double> regionForce;    ///< skin force per region, any contact (object, table, self) [N]
  /// Skin force per region from contacts with the target object only: what the tactile
  /// classes and the touch score read; all zero with no object [N].
  std::vector<double> objectRegionForce;
  double objectDisplacement = 0;      ///< [rad] or [m] (SceneObject::displacement)
  double objectCoordinate = 0;        ///< signed, poses the object [rad] or [m] (SceneObject::coordinate)
};

/// Failure labels of a trial; "" when it ran to its end.
struct TrialFailure {
  /// The integrator gave up (evaluation or step budget, Newton or error-test failures at its
  /// smallest step) while the state it had reached was finite and physical.
  static constexpr const char* kIntegrator = "integrator";
  /// The state itself ran away (AdvanceResult::diverged): a coordinate or speed not finite,
  /// or a speed above IntegratorSettings::runawaySpeed. The trial stops there instead of
  /// simulating on.
  static constexpr const char* kDiverged = "diverged";
};

/// Farthest a goal plus perturbation may lie outside a joint's range [rad] (validateTrialSpec):
/// the learner's goals lie inside the ranges and its perturbations within ±0.8 rad.
inline constexpr double kGoalMargin = 1.5707963267948966;

/// What ended a perturbation phase (PerturbationSchedule).
struct PhaseEnd {
  static constexpr const char* kPosture = "posture";    ///< its posture reached
  static constexpr const char* kDistance = "distance";  ///< the hand within d of the target
  static constexpr const char* kSettled = "settled";    ///< the arm at rest short of its posture
};

/// What happened in a trial.
struct TrialOutcome {
  TactileOutcome tactile;            ///< from contacts with the target object only
  EventReport event;                 ///< from the object's own motion only
  double firstContactTime = -1;      ///< first hand–object contact [s], −1 if none
  std::vector<double> switchTimes;   ///< when each perturbation phase ended [s]
  std::vector<double> switchDistances;  ///< palm–target distance at each switch [m]
  std::vector<ArmAngles> switchAngles;  ///< arm angles at each switch [rad]
  std::vector<std::string> switchCauses;  ///< PhaseEnd label of each switch
  std::string failure;               ///< TrialFailure label, "" if none
  std::string failureMessage;        ///< what ran away, or the integrator's words
  /// The integrator that produced this record: the spec's, or its fallback after a failure.
  IntegratorKind integrator = IntegratorKind::Cvode;
  /// "<kind> <failure label>: <failure message>" of the spec's integrator when the fallback
  /// ran (e.g. "cvode integrator: CVODE exceeded ..."), "" otherwise.
  std::string fallbackReason;
  double endTime = 0;                ///< [s]
  /// Steps, evaluations and Newton work of the run that made the record.
  IntegratorCounters counters;
};

/// A trial's outcome and time series.
struct TrialRecord {
  TrialOutcome outcome;
  std::vector<TrialSample> samples;
  std::vector<std::string> regionNames;  ///< names of TrialSample::regionForce
};

/// Checks an object name: a catalog name or "none".
/// @throws std::invalid_argument "object: ..." naming it and the valid names.
void validateObjectName(const std::string& object);
/// Checks that a placement lies in the reachable table region.
/// @throws std::invalid_argument "at: ..." with the region's bounds.
void validatePlacement(const TablePlacement& at);

/// Checks a spec before anything runs.
/// @throws std::invalid_argument naming the bad field (unknown object,
///         location out of reach, goal outside the joint limits, goal + Δ more than
///         kGoalMargin outside them, ...).
void validateTrialSpec(const TrialSpec& spec);

/// Runs one trial from the rest state. If the integration fails or diverges and the spec
/// names a fallback integrator of another kind (IntegratorSettings::fallback), the trial runs
/// again from the start with it, and the record is the second run's (TrialOutcome::integrator,
/// fallbackReason), unless that fails too and ends earlier. A failure that stands ends the
/// trial with its label, "integrator" or "diverged" (the record keeps everything up to then).
TrialRecord runTrial(const TrialSpec& spec);

}  // namespace causact
