// Stage 3: learning causative actions (paper §2.3.3, Appendix Algorithm 3).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "learning/cascade.h"
#include "learning/learner_config.h"
#include "learning/location_probe.h"
#include "learning/plan_activation.h"
#include "learning/reach_trainer.h"
#include "learning/replay_store.h"
#include "learning/stage_world.h"
#include "learning/trial_batches.h"
#include "learning/trial_record.h"

namespace causact::learning {

/// Two perturbations applied in sequence [rad].
struct PerturbationPair {
  std::array<double, 3> delta1{};
  std::array<double, 3> delta2{};
};

/// The causative-action network: (goal state, action-planning contents) → (Δ1, Δ2).
///
/// The paper's recurrence is unrolled into two perturbations; their six components are
/// selected one by one by a six-network cascade (Δ1 azimuth, pitch, elbow, then Δ2 …),
/// each network seeing the context and every earlier selection, so the whole sequence is
/// chosen consistently. Context: goal scaled to [−1, 1] (3 units), then the planned caused
/// action one-hot (squash, bend, open; 3 units).
class CausativeActionNetwork {
 public:
  CausativeActionNetwork() = default;
  /// @throws std::invalid_argument unless the cascade has context 6 and 6 components.
  CausativeActionNetwork(Cascade cascade, JointRanges goalRanges);

  const Cascade& getCascade() const { return cascade_; }
  Cascade& updCascade() { return cascade_; }
  const JointRanges& getGoalRanges() const { return goalRanges_; }

  /// Action-planning units for a planned caused action (one-hot, squash/bend/open).
  static std::array<double, 3> makePlanningInput(CausativeAction planned);
  Eigen::VectorXd makeContext(const std::array<double, 3>& goal,
                              const std::array<double, 3>& planning) const;
  /// Noise-free (Δ1, Δ2) for a planned action.
  PerturbationPair calcPerturbations(const std::array<double, 3>& goal,
                                     CausativeAction planned) const;

  bool operator==(const CausativeActionNetwork& o) const {
    return cascade_ == o.cascade_ && goalRanges_.lo == o.goalRanges_.lo &&
           goalRanges_.hi == o.goalRanges_.hi;
  }

 private:
  Cascade cascade_;
  JointRanges goalRanges_;
};

CausativeActionNetwork makeCausativeActionNetwork(const CausativeConfig& config,
                                                  std::mt19937_64& rng);

/// Everything stage 3 changes while it learns; a value (copy, save, restore).
struct CausativeTrainerState {
  CausativeActionNetwork network;
  PlanActivationNetwork plan;
  ReplayStore store;      ///< (context → Δ1, Δ2 components, score)
  int trial = 0;          ///< exploration trials run so far (the schedules' clock)
  int noiseStep = 0;
  std::mt19937_64 rng;
  std::deque<LocationProbe> probes;  ///< probes to run before the next exploration trial
  int probeTrials = 0;    ///< probe trials run so far (not counted in `trial`)

  bool operator==(const CausativeTrainerState& o) const {
    return network == o.network && plan == o.plan && store == o.store && trial == o.trial &&
           noiseStep == o.noiseStep && rng == o.rng && probes == o.probes &&
           probeTrials == o.probeTrials;
  }
};

/// @throws std::invalid_argument if config.objects is empty or has duplicate names.
CausativeTrainerState makeCausativeTrainerState(const CausativeConfig& config, std::uint64_t seed);

/// A planned causative trial.
struct CausativeTrialPlan {
  TrialRecord record;   ///< perturbation holds Δ1 then Δ2
  Location at;
  CausativeObject object;
  std::array<double, 3> delta1{}, delta2{};  ///< with noise [rad]
  std::size_t seenIndex = 0;                 ///< index of `at` among the seen locations
  std::size_t seenCount = 0;                 ///< number of seen locations
  int objectIndex = 0;                       ///< index of `object` in config.objects
  std::optional<LocationProbe> probe;        ///< set when the trial is a probe
};

/// The first half of a trial of Algorithm 3: a random object of config.objects at a random
/// seen location; the reach network gives the goal; the plan activation network gives the
/// plan [P1, P2]; exploring, the agent activates "cause" experimentally, which wins the
/// motor-program competition and enables the causative network; the planned caused action
/// feeds the causative network from the start; the cascade gives (Δ1, Δ2) with annealed noise.
CausativeTrialPlan planCausativeTrial(const CausativeConfig& config, CausativeTrainerState& state,
                                      const ReachNetwork& reach, StageWorld& world,
                                      const std::vector<Location>& seen);

/// The second half: when the world reports an event a, the item (goal, planning unit of a)
/// → (Δ1, Δ2) is logged if its score reaches the threshold and the network retrains; the
/// plan activation network learns category → [cause, a]. Success: a is the event the object
/// affords.
TrialRecord learnFromCausativeTrial(const CausativeConfig& config, CausativeTrainerState& state,
                                    const CausativeTrialPlan& plan, const CausativeResult& result);

/// One whole trial: plan, act, learn.
TrialRecord runCausativeTrial(const CausativeConfig& config, CausativeTrainerState& state,
                              const ReachNetwork& reach, StageWorld& world,
                              const std::vector<Location>& seen);

/// `trials` exploration trials (and the probes they lead to, ProbeParams) in batches of
/// config.replay.trialsPerUpdate, run on `worlds` side by side (trial_batches.h); the
/// records do not depend on the number of worlds. As trainSimple, with probes on a call
/// ends once its explorations are planned and the waiting probes stay in `state`; batchDone
/// is called after each batch.
std::vector<TrialRecord> trainCausative(const CausativeConfig& config, CausativeTrainerState& state,
                                        const ReachNetwork& reach,
                                        const std::vector<StageWorld*>& worlds,
                                        const std::vector<Location>& seen, int trials,
                                        const BatchDone& batchDone = {});
/// The same on one world.
std::vector<TrialRecord> trainCausative(const CausativeConfig& config, CausativeTrainerState& state,
                                        const ReachNetwork& reach, StageWorld& world,
                                        const std::vector<Location>& seen, int trials);

/// Noise-free causative action (evaluation): the plan for the object's category is executed;
/// a plan whose first step is not "cause" does not enable the causative network and fails
/// (outcome "no-cause-plan", no world trial).
TrialRecord runCausativeEvaluationTrial(const ReachNetwork& reach,
                                        const CausativeActionNetwork& causative,
                                        const PlanActivationNetwork& plan,
                                        const CausativeObject& object, StageWorld& world,
                                        const Location& at);

/// Success rate over every location × object, `trialsPerObject` each.
double evaluateCausative(const ReachNetwork& reach, const CausativeActionNetwork& causative,
                         const PlanActivationNetwork& plan,
                         const std::vector<CausativeObject>& objects, StageWorld& world,
                         const std::vector<Location>& locations, int trialsPerObject = 1);

}  // namespace causact::learning
