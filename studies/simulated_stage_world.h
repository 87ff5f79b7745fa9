// The simulator seen through the learner's interface (learning::StageWorld).
#pragma once

#include <memory>
#include <vector>

#include "biomech/retina/retina.h"
#include "biomech/workspace.h"
#include "control/trial.h"
#include "learning/learner_config.h"
#include "learning/stage_world.h"

namespace causact {

/// The trial length, removal distance d and reach tolerance of each stage's trials.
struct StageTrials {
  learning::TrialParams reach, simple, causative;
};

/// The three stages' trial settings of `config`.
inline StageTrials stageTrials(const learning::LearnerConfig& config) {
  return {config.reach.trial, config.simple.trial, config.causative.trial};
}

/// Sets a stage's trial length, d, reach tolerance and settle rule (`stage`) on `spec`: how
/// every stage trial, and the failure study's re-run of one, is specified.
void applyStageTrialParams(TrialSpec& spec, const learning::TrialParams& stage);

/// `goal` clamped into `arm`'s joint ranges (network outputs may stray) [rad].
ArmAngles clampToJointRanges(const std::array<double, 3>& goal, const ArmParameters& arm);

/// Runs the trainers' trials in the full world: the retina for percepts,
/// runTrial() for reaches, with every physical setting taken from `trial`.
class SimulatedStageWorld : public learning::StageWorld {
 public:
  /// `trial` supplies integrator, PID, world, tactile and event settings; `stages`
  /// the duration, d and reach tolerance of reach, simple and causative trials.
  explicit SimulatedStageWorld(TrialSpec trial, StageTrials stages = {}, Camera eye = {},
                               TableWorkspace workspace = {});

  /// Uniform in radius and azimuth over the workspace.
  learning::Location randomReachableLocation(std::mt19937_64& rng) override;
  learning::Percept perceive(const learning::Location& at, const std::string& object) override;
  learning::ReachResult reach(const learning::Location& at, const std::string& object,
                              const std::array<double, 3>& goal) override;
  learning::ReachResult plainReach(const learning::Location& at, const std::string& object,
                                   const std::array<double, 3>& goal) override;
  learning::SimpleResult simpleAction(const learning::Location& at, const std::string& object,
                                      const std::array<double, 3>& goal,
                                      const std::array<double, 3>& perturbation) override;
  learning::CausativeResult causativeAction(const learning::Location& at,
                                            const std::string& object,
                                            const std::array<double, 3>& goal,
                                            const std::array<double, 3>& delta1,
                                            const std::array<double, 3>& delta2) override;

  /// Trials run so far and how many of them failed (integrator).
  int trialCount() const { return trials_; }
  int failureCount() const { return failures_; }
  /// Trials whose record the fallback integrator made after the first integration failed
  /// (IntegratorSettings::fallback); a failure counted above may be among them.
  int fallbackCount() const { return fallbacks_; }

 private:
  TrialRecord run(const learning::TrialParams& stage, const std::string& object,
                  const learning::Location& at, const std::array<double, 3>& goal,
                  std::vector<ArmAngles> perturbations, bool stopAtFullTouch = false);

  TrialSpec trial_;
  StageTrials stages_;
  Retina retina_;
  TableWorkspace workspace_;
  int trials_ = 0;
  int failures_ = 0;
  int fallbacks_ = 0;
};

/// `count` default SimulatedStageWorlds, one per thread of a stage or an evaluation.
class SimulatedWorlds {
 public:
  explicit SimulatedWorlds(int count, const StageTrials& stages = {});
  /// The worlds as the trainers and learning::runOnWorlds take them.
  const std::vector<learning::StageWorld*>& pointers() const { return pointers_; }
  int trialCount() const;    ///< trials run so far, all worlds
  int failureCount() const;  ///< of which failed (integrator or diverged)
  int fallbackCount() const; ///< of which the fallback integrator made the record

 private:
  /// A per-world count summed over the worlds.
  int sum(int (SimulatedStageWorld::*count)() const) const;

  std::vector<std::unique_ptr<SimulatedStageWorld>> owned_;
  std::vector<learning::StageWorld*> pointers_;
};

}  // namespace causact
