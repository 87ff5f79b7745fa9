// Running one developmental stage's training in the full world (Algorithms 1–3), shared by
// `causact train` and `causact curriculum`.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "learning/learner_config.h"
#include "learning/model_file.h"
#include "learning/stage.h"
#include "learning/stage_world.h"
#include "learning/trial_record.h"

namespace causact {

/// What one stage's training produced.
struct StageRun {
  learning::Stage stage = learning::Stage::Reach;
  std::vector<learning::TrialRecord> curve;  ///< one record per training trial
  double wallSeconds = 0;
  int simulatedTrials = 0;
  int failedTrials = 0;
  int fallbackTrials = 0;  ///< whose record the fallback integrator made (IntegratorSettings)
};

/// Throws unless every jittered placement `stage` may train at stays in the reachable region
/// (requireJitteredPlacementsInside with the stage's placementJitter; reach has none).
/// Commands call it before writing anything.
/// @throws BadInput naming the location and the config key.
void requireStagePlacementsInside(learning::Stage stage, const learning::LearnerConfig& config,
                                  const std::vector<learning::Location>& seen);

struct StageCheckpoint;

/// How a stage's training checkpoints and resumes (stage_checkpoint.h).
struct StageResume {
  /// Continue from this checkpoint of the same stage instead of a fresh trainer (nullptr:
  /// start afresh). Its records, counts and wall time come first in the stage's run.
  const StageCheckpoint* from = nullptr;
  /// Called at a batch boundary once `every` more exploration trials have been learnt from,
  /// at the stage's end, and when a stop is requested (stop_request.h), with the stage as it
  /// stands; after the stop request's call, training throws StopRequested.
  std::function<void(const StageCheckpoint&)> save;
  int every = 100;  ///< exploration trials between checkpoints
};

/// Trains `stage` with `config` and `seed`, reading the
/// earlier stages from `model` and storing the new trainer state into it. Simple and
/// causative train at `seen`. `threads` worlds run each batch of trials side by side (the
/// records do not depend on it). One training call; prints progress to stderr after every
/// 100 exploration trials.
/// With `resume`, continues from its checkpoint and saves checkpoints as it says.
/// @throws BadInput if an earlier stage is missing from `model` or `seen` is empty.
/// @throws StopRequested after the checkpoint that a stop request made.
StageRun trainStage(learning::Stage stage, const learning::LearnerConfig& config,
                    std::uint64_t seed, const std::vector<learning::Location>& seen,
                    learning::ModelFile& model, int threads = 1,
                    const StageResume& resume = {});

/// Called as each stage of trainStagesSideBySide ends, one call at a time, with its run and
/// the model holding every stage stored so far.
using StageDone = std::function<void(const StageRun& run, const learning::ModelFile& model)>;

/// Called on a side-by-side stage's thread once it is stored, with the stage and a model
/// holding the reach network and that stage.
using StageTrained =
    std::function<void(learning::Stage stage, const learning::ModelFile& stageModel)>;

/// Trains `stages` (each readsOnlyTheReachNetwork) at once, one thread per stage, each with
/// `threads` worlds, as trainStage would one after another: each trainer starts from `seed`
/// and `model`'s reach network, so the records and networks are the same as in curriculum
/// order (a stage's wall time is then its time alongside the others). The causative stage,
/// the longest, keeps its scheduling priority; the others run at nice +10 (Linux, per
/// thread), so they take the cores it leaves idle and do not slow it. As each stage ends its
/// state is stored into `model` and `done` is called (under a lock, on that stage's thread).
/// Then, on the same thread but outside the lock (so the others go on training and storing),
/// `then` is called with the stage's name and a model holding the reach network and that
/// stage (`causact curriculum` evaluates it there). If a stage or its `then` throws, the
/// others run to their end first; then the first error is rethrown.
/// @throws BadInput as trainStage, or if a stage does not read only the reach network.
/// `resumeOf(stage)`, if set, gives each stage's StageResume (trainStage).
void trainStagesSideBySide(const std::vector<learning::Stage>& stages,
                           const learning::LearnerConfig& config, std::uint64_t seed,
                           const std::vector<learning::Location>& seen,
                           learning::ModelFile& model, int threads, const StageDone& done,
                           const StageTrained& then = {},
                           const std::function<StageResume(learning::Stage)>& resumeOf = {});

}  // namespace causact
