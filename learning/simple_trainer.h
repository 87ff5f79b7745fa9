// Stage 2: learning simple motor programs — grasp, slap, punch (paper §2.3.2, Appendix Algorithm 2).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "learning/cascade.h"
#include "learning/learner_config.h"
#include "learning/location_probe.h"
#include "learning/reach_trainer.h"
#include "learning/replay_store.h"
#include "learning/stage_world.h"
#include "learning/trial_batches.h"
#include "learning/trial_record.h"

namespace causact::learning {

/// The simple-action network: (goal state, program) → perturbation Δ through the cascade
/// N1 → N2 → N3 (paper Figure 5). Context: the goal scaled from `goalRanges` to [−1, 1]
/// (3 units) then the program one-hot (grasp, slap, punch; 3 units).
class SimpleActionNetwork {
 public:
  SimpleActionNetwork() = default;
  /// @throws std::invalid_argument unless the cascade has context 6 and 3 components.
  SimpleActionNetwork(Cascade cascade, JointRanges goalRanges);

  const Cascade& getCascade() const { return cascade_; }
  Cascade& updCascade() { return cascade_; }
  const JointRanges& getGoalRanges() const { return goalRanges_; }

  Eigen::VectorXd makeContext(const std::array<double, 3>& goal, SimpleProgram program) const;
  /// Noise-free perturbation [rad].
  std::array<double, 3> calcPerturbation(const std::array<double, 3>& goal,
                                         SimpleProgram program) const;

  bool operator==(const SimpleActionNetwork& o) const {
    return cascade_ == o.cascade_ && goalRanges_.lo == o.goalRanges_.lo &&
           goalRanges_.hi == o.goalRanges_.hi;
  }

 private:
  Cascade cascade_;
  JointRanges goalRanges_;
};

/// A fresh, randomly initialised simple-action network for `config`.
SimpleActionNetwork makeSimpleActionNetwork(const SimpleConfig& config, std::mt19937_64& rng);

/// Goal scaled from `ranges` to [−1, 1] (the goal part of the cascades' context).
Eigen::Vector3d scaleGoal(const std::array<double, 3>& goal, const JointRanges& ranges);

/// Everything stage 2 changes while it learns; a value (copy, save, restore).
struct SimpleTrainerState {
  SimpleActionNetwork network;
  ReplayStore store;      ///< (context → Δ components, score)
  int trial = 0;          ///< trials run so far
  int noiseStep = 0;      ///< noise-schedule clock
  std::mt19937_64 rng;    ///< all of stage 2's randomness
  std::deque<LocationProbe> probes;  ///< probes to run before the next exploration trial
  int probeTrials = 0;    ///< probe trials run so far (not counted in `trial`)

  bool operator==(const SimpleTrainerState& o) const {
    return network == o.network && store == o.store && trial == o.trial &&
           noiseStep == o.noiseStep && rng == o.rng && probes == o.probes &&
           probeTrials == o.probeTrials;
  }
};

SimpleTrainerState makeSimpleTrainerState(const SimpleConfig& config, std::uint64_t seed);

/// A planned simple-action trial.
struct SimpleTrialPlan {
  TrialRecord record;
  Location at;
  SimpleProgram program = SimpleProgram::Grasp;  ///< requested
  std::array<double, 3> delta{};                 ///< Δ with noise [rad]
  std::size_t seenIndex = 0;                     ///< index of `at` among the seen locations
  std::size_t seenCount = 0;                     ///< number of seen locations
  std::optional<LocationProbe> probe;             ///< set when the trial is a probe
};

/// The first half of a trial of Algorithm 2: a random seen location and a random program;
/// the program wins the motor-program competition and enables the simple-action network;
/// the reach network gives the goal; the cascade gives Δ with annealed noise.
/// @throws std::invalid_argument if `seen` is empty.
SimpleTrialPlan planSimpleTrial(const SimpleConfig& config, SimpleTrainerState& state,
                                const ReachNetwork& reach, StageWorld& world,
                                const std::vector<Location>& seen);

/// The second half: on a rich tactile class scoring at or above the threshold, log (goal,
/// *the class that occurred*) → Δ and retrain.
TrialRecord learnFromSimpleTrial(const SimpleConfig& config, SimpleTrainerState& state,
                                 const SimpleTrialPlan& plan, const SimpleResult& result);

/// One whole trial: plan, act, learn.
TrialRecord runSimpleTrial(const SimpleConfig& config, SimpleTrainerState& state,
                           const ReachNetwork& reach, StageWorld& world,
                           const std::vector<Location>& seen);

/// `trials` exploration trials (and the probes they lead to, ProbeParams) in batches of
/// config.replay.trialsPerUpdate, run on `worlds` side by side (trial_batches.h); the
/// records do not depend on the number of worlds. The call ends once its `trials`
/// explorations are planned, possibly on a short batch; probes still waiting stay in
/// `state` for the next call, so with probes on, two calls are not one call of both sizes
/// (a stage is trained by one call; batchDone, after each batch, reports its progress).
std::vector<TrialRecord> trainSimple(const SimpleConfig& config, SimpleTrainerState& state,
                                     const ReachNetwork& reach,
                                     const std::vector<StageWorld*>& worlds,
                                     const std::vector<Location>& seen, int trials,
                                     const BatchDone& batchDone = {});
/// The same on one world.
std::vector<TrialRecord> trainSimple(const SimpleConfig& config, SimpleTrainerState& state,
                                     const ReachNetwork& reach, StageWorld& world,
                                     const std::vector<Location>& seen, int trials);

/// Noise-free simple action (evaluation); success = the rich class equals `program`.
TrialRecord runSimpleEvaluationTrial(const ReachNetwork& reach, const SimpleActionNetwork& simple,
                                     const std::string& object, StageWorld& world,
                                     const Location& at, SimpleProgram program);

/// Success rate over every location × program, `trialsPerProgram` each.
double evaluateSimple(const ReachNetwork& reach, const SimpleActionNetwork& simple,
                      const std::string& object, StageWorld& world,
                      const std::vector<Location>& locations, int trialsPerProgram = 1);

}  // namespace causact::learning
