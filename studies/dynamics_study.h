// The dynamics study (`causact study dynamics`): for every action a model has learned —
// touch (reach), grasp, slap and punch (simple), each causative object's event — at one
// location, a representative successful trial and, where one exists, a failed one, each
// recorded as a `causact trial` directory with its dynamics figure (`plot trial`) and its
// filmstrip, all shown on one static HTML page (docs/outputs.md, "study dynamics --out DIR").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "studies/failure_study.h"

namespace causact {

/// How to run the study.
struct DynamicsStudyOptions {
  std::string location;    ///< a location name; "": the first "seen" location
  std::vector<learning::Stage> stages;  ///< stages whose actions to show; empty: all trained
  int trials = 10;         ///< evaluation trials per action at the location (jittered ≤ 1 cm)
  std::uint64_t seed = 1;  ///< the evaluation's jitter seed
  int threads = 1;         ///< evaluation workers; results do not depend on it
  int frames = 6;          ///< filmstrip frames
  std::string view = "side";  ///< filmstrip view: side, top or eye
};

/// One evaluation trial picked for the page.
struct PickedTrial {
  std::size_t row = 0;   ///< index into the evaluation rows
  int index = 0;         ///< the trial's number within its action, from 0 (0: exact placement)
  bool success = false;  ///< as the evaluation recorded it
};

/// The rows of each action (one stage and request), in order of first appearance; each
/// group's rows in row order (the evaluation's trial order within the action).
std::vector<std::vector<std::size_t>> groupByAction(const std::vector<EvaluationRow>& rows);

/// Per action (groupByAction), in that order: its first
/// successful trial — the representative: the first trial is at the exact placement and later
/// ones are jittered, so it is the least moved success — and its first failed one, if any.
std::vector<PickedTrial> pickRepresentativeTrials(const std::vector<EvaluationRow>& rows);

/// The action a row asks for: "touch", the simple program, or "<event> (<object>)".
std::string actionName(const EvaluationRow& row, const learning::LearnerConfig& config);

/// A folder or file name for an action: its letters and digits, other runs of characters as
/// one '-' ("bend (lever)" → "bend-lever").
std::string actionSlug(const std::string& action);

/// Runs the study on the models in `models` and writes `out` (which must be absent or empty):
/// evaluation.csv, one folder per picked trial (trial/, dynamics.png, filmstrip.png),
/// study.json and index.html. Returns study.json's content.
/// @throws BadInput for a bad model directory, location or option; nothing is written then.
nlohmann::json runDynamicsStudy(const std::string& models, const std::string& out,
                                const DynamicsStudyOptions& options);

}  // namespace causact
