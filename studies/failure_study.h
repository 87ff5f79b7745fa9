// The failure study (paper §4: most failures come from "the simplicity of the feedback motor
// controller" and from "complex Coriolis forces"): every evaluation trial re-run from its row
// of evaluation.csv, each failed one labelled by its mechanism (failure_mechanism.h), and
// every trial re-run again under counterfactual controllers — gravity, velocity-dependent and
// computed-torque feed-forward (feedforward.h), and doubled PID gains — to count the failures
// each rescues and the successes it breaks (the actions were learned under the plain PID).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/trial.h"
#include "learning/learner_config.h"
#include "learning/stage.h"
#include "studies/failure_mechanism.h"

namespace causact {

/// One row of evaluation.csv: enough to re-run its trial.
struct EvaluationRow {
  learning::Stage stage = learning::Stage::Reach;
  std::string request;   ///< "reach", the program, or the object
  std::string location, set;
  double x = 0, y = 0;   ///< placement, W [m]
  bool success = false;
  std::string outcome;
  ArmAngles goal{};                    ///< [rad]
  std::vector<ArmAngles> perturbations;  ///< none, Δ, or Δ1 and Δ2 [rad]
};

/// The rows of an evaluation.csv file.
/// @throws BadInput naming the file and line if it is missing or malformed.
std::vector<EvaluationRow> readEvaluationCsv(const std::string& path);

/// A controller a trial is re-run with.
struct Counterfactual {
  std::string name;            ///< column and key name
  FeedforwardKind feedforward = FeedforwardKind::None;
  double gainScale = 1.0;      ///< factor on kp, ki, kd
};

/// (a) gravity, (b) velocity, (c) gravity+velocity, (d) computed-torque feed-forward and
/// (e) gains-x2, in that order.
const std::vector<Counterfactual>& counterfactuals();

/// The trial spec of `row` as the evaluation ran it (SimulatedStageWorld: the stage's trial
/// settings and object from `config`, the goal clamped to the joint ranges; reach trials stop
/// at the first full touch), with the controller `c`.
TrialSpec makeRowSpec(const EvaluationRow& row, const learning::LearnerConfig& config,
                      const Counterfactual& c = {});

/// What `row` asked for: a touch, its program's class, or its object's event.
/// @throws BadInput if the request names no program or configured object.
RequestedOutcome requestedOutcome(const EvaluationRow& row, const learning::LearnerConfig& config);

/// One evaluation trial, re-run plainly and under every counterfactual.
struct StudiedTrial {
  EvaluationRow row;
  bool success = false;        ///< of the plain re-run
  bool reproduced = false;     ///< the plain re-run's success equals the row's
  FailureLabel label;          ///< set when !success
  double velocityShare = 0;    ///< calcVelocityTorqueShare of the plain re-run [1]
  std::vector<bool> counterfactualSuccess;  ///< in counterfactuals() order
  std::vector<std::string> counterfactualLabel;  ///< mechanism, or "success"
  std::string failure;         ///< the plain re-run's failure label (TrialFailure), "" if none
  std::string fallbackReason;  ///< the plain re-run's TrialOutcome::fallbackReason
};

/// Re-runs every row on `threads` threads (results do not depend on it).
std::vector<StudiedTrial> runFailureStudy(const std::vector<EvaluationRow>& rows,
                                          const learning::LearnerConfig& config, int threads);

/// failures.csv: one row per failed trial (stage, request, location, set, x, y, outcome,
/// mechanism, detail, radial/lateral offset, velocity share, then each counterfactual's result,
/// then the plain re-run's fallback_reason).
std::string failuresCsv(const std::vector<StudiedTrial>& trials);
/// trials.csv: every trial, with its velocity share, each counterfactual's success, and the
/// plain re-run's failure label and fallback_reason.
std::string studiedTrialsCsv(const std::vector<StudiedTrial>& trials);
/// summary.json: per stage, request and set, the failures each counterfactual rescues and the
/// successes it breaks (counts and shares); mechanism counts; the velocity share of failed
/// against successful trials (means, one-sided unpaired t-test failed > successful).
nlohmann::json summarizeFailureStudy(const std::vector<StudiedTrial>& trials);

}  // namespace causact
