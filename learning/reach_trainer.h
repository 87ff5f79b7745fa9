// Stage 1: learning goal arm states for reaching (paper §2.3.1, Appendix Algorithm 1).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "learning/learner_config.h"
#include "learning/mlp.h"
#include "learning/replay_store.h"
#include "learning/stage_world.h"
#include "learning/trial_batches.h"
#include "learning/trial_record.h"

namespace causact::learning {

/// The reach network: percept → goal joint angles (3 → 3 hidden → 3, logistic), with the
/// scalings it was trained with. Inputs are mapped from `percept` ranges to [−1, 1];
/// outputs in [0, 1] are mapped onto the joint ranges.
class ReachNetwork {
 public:
  ReachNetwork() = default;
  /// @throws std::invalid_argument if `net` is not 3 → · → 3 or a range is empty.
  ReachNetwork(Mlp net, PerceptRanges percept, JointRanges joints);

  const Mlp& getNetwork() const { return net_; }
  Mlp& updNetwork() { return net_; }
  const PerceptRanges& getPerceptRanges() const { return percept_; }
  const JointRanges& getJointRanges() const { return joints_; }

  Eigen::VectorXd makeInput(const Percept& p) const;
  /// Joint angles [rad] → network target in [0, 1]³ (clamped).
  Eigen::VectorXd makeTarget(const std::array<double, 3>& angles) const;
  /// Network output → joint angles [rad].
  std::array<double, 3> toAngles(const Eigen::VectorXd& output) const;
  /// Goal motor state for a percept, noise free [rad].
  std::array<double, 3> calcGoal(const Percept& p) const;

  bool operator==(const ReachNetwork& o) const;

 private:
  Mlp net_;
  PerceptRanges percept_;
  JointRanges joints_;
};

/// A fresh, randomly initialised reach network for `config`.
ReachNetwork makeReachNetwork(const ReachConfig& config, std::mt19937_64& rng);

/// A reach trial that touched nothing (or failed) at the schedule's noise, for
/// ReachConfig::missNoise.
struct ReachMiss {
  int trial = 0;                    ///< its index (TrialRecord::trial)
  std::array<double, 3> input{};    ///< the network input of its percept (each −1…1)
  bool operator==(const ReachMiss& o) const { return trial == o.trial && input == o.input; }
};

/// Everything stage 1 changes while it learns; a value (copy, save, restore).
struct ReachTrainerState {
  ReachNetwork network;
  ReplayStore store;           ///< (percept input → target in [0,1]³, touch score)
  int trial = 0;               ///< trials run so far (drives the threshold schedule)
  int noiseStep = 0;           ///< noise-schedule clock (trials or logged items)
  std::mt19937_64 rng;         ///< all of stage 1's randomness
  /// Misses within missNoise.window trials of the newest, oldest first (empty when
  /// missNoise is off: only a miss changes it)
  std::vector<ReachMiss> misses;

  bool operator==(const ReachTrainerState& o) const {
    return network == o.network && store == o.store && trial == o.trial &&
           noiseStep == o.noiseStep && rng == o.rng && misses == o.misses;
  }
};

/// The noise ReachConfig::missNoise asks for at network input `input` for trial `trial`:
/// amplitude · min(1, m / misses), m = misses of the `window` trials before it within
/// `radius` (Euclidean, input units); 0 when off.
double calcMissNoise(const MissNoiseParams& params, const std::vector<ReachMiss>& misses,
                     int trial, const Eigen::VectorXd& input);

/// Initial state: the engine seeded with `seed`, then a random network drawn from it.
ReachTrainerState makeReachTrainerState(const ReachConfig& config, std::uint64_t seed);

/// A planned reach trial: where, what the eye saw, and the record so far (goal with noise).
struct ReachTrialPlan {
  TrialRecord record;
  Location at;
  Percept percept;
  bool missNoiseRaised = false;  ///< the miss noise was above the schedule's (record.noise)
};

/// The first half of a trial of Algorithm 1: a random reachable location; percept; goal =
/// network output + annealed noise (reflected into the goal range), or the miss noise there
/// if larger (ReachConfig::missNoise). Advances the trial counter (and the noise clock, if
/// it counts trials).
ReachTrialPlan planReachTrial(const ReachConfig& config, ReachTrainerState& state,
                              StageWorld& world);

/// A reach trial's outcome and, if it ran, the goal check's (ReachConfig::checkTouchGoal).
struct CheckedReach {
  ReachResult reach;
  std::optional<ReachResult> goalCheck;  ///< plain reach to reach.bestTouchAngles
};

/// The reach of a planned trial, and, if config.checkTouchGoal is set and the touch would be
/// logged (it touched with a touch score at or above the trial's logging threshold), a plain
/// reach to its best touch posture.
CheckedReach reachAndCheck(const ReachConfig& config, StageWorld& world, const ReachTrialPlan& plan);

/// The second half: if touched with a touch score at or above the rising threshold, and the
/// goal check (if it ran) neither failed, gave a rich class nor, if config.checkNeedsTouch,
/// touched nothing (outcome touch_goal_<class>, touch_goal_failed or touch_goal_none, not
/// logged), log
/// (percept → best touch angles, score) and retrain on the whole store (epochsPerRetrain
/// shuffled passes, rate × score per item). A trial that touched nothing or failed at the
/// schedule's noise is kept among the state's misses when missNoise is on (older ones out of
/// its window dropped); one whose noise the misses raised is not, so that misses the raised
/// noise causes do not keep it raised.
TrialRecord learnFromReachTrial(const ReachConfig& config, ReachTrainerState& state,
                                const ReachTrialPlan& plan, const CheckedReach& result);

/// One whole trial: plan, reach, learn.
TrialRecord runReachTrial(const ReachConfig& config, ReachTrainerState& state, StageWorld& world);

/// `trials` trials in batches of config.replay.trialsPerUpdate (trial_batches.h): a batch is
/// planned in order, run on `worlds` side by side, and learnt from in order. The records do
/// not depend on the number of worlds. batchDone, if set, is called after each batch.
std::vector<TrialRecord> trainReach(const ReachConfig& config, ReachTrainerState& state,
                                    const std::vector<StageWorld*>& worlds, int trials,
                                    const BatchDone& batchDone = {});
/// The same on one world.
std::vector<TrialRecord> trainReach(const ReachConfig& config, ReachTrainerState& state,
                                    StageWorld& world, int trials);

/// Noise-free plain reach to the object at `at`, run to the trial's end (evaluation);
/// success = touched; the outcome is the rich class it produced, if any, else touch or none.
TrialRecord runReachEvaluationTrial(const ReachNetwork& network, const std::string& object,
                                    StageWorld& world, const Location& at);

/// Touch rate of noise-free reaches, `trialsPerLocation` at each of `locations`.
double evaluateReach(const ReachNetwork& network, const std::string& object, StageWorld& world,
                     const std::vector<Location>& locations, int trialsPerLocation = 1);

}  // namespace causact::learning
