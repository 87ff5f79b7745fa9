// The evaluation trials a study of trained models works on: those of an earlier evaluation or
// curriculum (`--from`), or of a fresh evaluation of the models, as `causact evaluate` would run
// it; shared by `study failures` and `study learned-vs-optimal`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "learning/learner_config.h"
#include "learning/stage.h"
#include "studies/failure_study.h"

namespace causact {

/// Where the rows come from.
struct StudySource {
  std::string models;     ///< model directory; default: <from>/models when --from has one
  std::string from;       ///< an evaluation or curriculum directory to reuse
  std::string locations;  ///< for a fresh evaluation; default: the models' locations.csv
  int trials = 1;         ///< fresh evaluation: trials per cell
  std::uint64_t seed = 1; ///< fresh evaluation: placement jitter seed
  int threads = 1;        ///< fresh evaluation: workers
  std::vector<learning::Stage> stages;  ///< fresh evaluation: stages (empty: all trained)
};

struct StudyRows {
  std::string models;               ///< the model directory used
  learning::LearnerConfig config;   ///< its config.json, or the default
  std::vector<EvaluationRow> rows;
};

/// Checks the models (their world revision), reads their configuration and the rows, and
/// creates `out` (which must be absent or empty); a fresh evaluation's evaluation.csv is written
/// there first. Everything that can be refused is refused before `out` is created.
/// @throws BadInput naming the option at fault.
StudyRows prepareStudyRows(StudySource source, const std::string& out);

}  // namespace causact
