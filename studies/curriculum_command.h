// `causact curriculum`: the whole developmental curriculum (reach → simple → causative),
// evaluated at seen and unseen locations, with the paper's Figure 7 beside ours.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "learning/stage.h"

namespace CLI {
class App;
}

namespace causact {

struct CurriculumRequest {
  std::string out;                  ///< directory to create (must not hold files)
  std::string resume;               ///< or: the stopped run to finish (its DIR or DIR.incomplete)
  bool seedGiven = false;           ///< --seed was given (a resumed run must have the same)
  bool configGiven = false;         ///< --config was given (a resumed run must have the same)
  int checkpointEvery = 100;        ///< exploration trials between a stage's checkpoints
  std::string config = "default";   ///< "default", "smoke", or a JSON file
  std::string locations;            ///< locations CSV; built-in locations if empty
  std::string models;               ///< optional: start from the stages in this directory
  std::vector<learning::Stage> stages;  ///< stages to train (in curriculum order); empty: all
  std::uint64_t seed = 1;           ///< every stage's trainer and the evaluation jitter
  int threads = 1;                  ///< worlds for training batches and evaluation; results do not depend on it
  int trials = 5;                   ///< evaluation trials per cell (repeats jittered by ≤ 1 cm)
};

/// Trains the requested stages in curriculum order (each with `seed`); simple and causative,
/// which read only the reach network, train side by side (trainStagesSideBySide: the same
/// records and networks, `threads` worlds each; run.json's timings name them under
/// "side_by_side", and each one's wall time is then its time alongside the other), checkpointing
/// `out`/models/ (model.causact, config.json, locations.csv, world.json: usable by `evaluate --models`)
/// and writing `out`/learning_<stage>.csv after each stage. Every stage the model holds is
/// evaluated (EvaluationRun: planned up front, so the results are those of `evaluate` on the
/// finished model): side-by-side stages and reach as soon as each side-by-side stage ends, on
/// its thread while the other trains on; the rest after training (run.json's
/// timings.evaluation: wall_s is the time after training, stages_wall_s each stage's own).
/// Then writes `out`/summary.json, `out`/evaluation.csv, `out`/figure7.png (via
/// notebooks_data/figure7.py and /usr/bin/python3; skipped with a warning if that fails),
/// `out`/config.json, `out`/locations.csv and `out`/run.json (version, seed, stage and
/// evaluation timings); prints a results table.
/// Everything is written under `out`.incomplete and renamed to `out` at the end
/// (StagedDirectory); each stage writes checkpoint_<stage>.json there every
/// `checkpointEvery` exploration trials and at its end (StageCheckpoint). With `resume`, the
/// stopped run's directory is taken over: its request (run_request.json: version, seed,
/// configuration, stages, evaluation trials, models) is reused, each stage continues from its
/// checkpoint, and every stage is evaluated again, so the files are those of a run that was
/// never stopped.
/// @throws BadInput for a bad request (nothing is written then), or a resume whose build,
///   seed or configuration differs from the stopped run's.
/// @throws StopRequested after SIGINT or SIGTERM, once every training stage wrote its checkpoint.
void runCurriculum(const CurriculumRequest& request);

/// Registers `curriculum` on `app`: its options, and a callback that runs it.
void addCurriculumCommand(CLI::App& app);

}  // namespace causact
