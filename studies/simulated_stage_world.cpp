#include "studies/simulated_stage_world.h"

#include <algorithm>
#include <cmath>

#include "objects/object_catalog.h"

namespace causact {

using learning::CausativeAction;
using learning::SimpleProgram;

SimulatedStageWorld::SimulatedStageWorld(TrialSpec trial, StageTrials stages, Camera eye,
                                         TableWorkspace workspace)
    : trial_(std::move(trial)), stages_(stages), retina_(eye), workspace_(workspace) {}

learning::Location SimulatedStageWorld::randomReachableLocation(std::mt19937_64& rng) {
  // uniform in radius and azimuth (not by area): the nearer arcs, where the touching postures
  // are narrowest, get proportionally more trials (choice measured: docs/experiments.md,
  // "Reach stage: sampling the workspace")
  std::uniform_real_distribution<double> ur(workspace_.minRadius, workspace_.maxRadius);
  std::uniform_real_distribution<double> ua(workspace_.minAzimuth, workspace_.maxAzimuth);
  const double r = ur(rng), a = ua(rng);
  return {"random", r * std::cos(a), r * std::sin(a)};
}

learning::Percept SimulatedStageWorld::perceive(const learning::Location& at,
                                                const std::string& object) {
  World world(trial_.world, makeObject(object), {at.x, at.y});
  const SimTK::State state = world.restState();
  const RetinalPercept p = retina_.see(world.system(), state, world.object()->bodies(),
                                       world.object()->referencePoint(state));
  return {p.centroidX, p.centroidY, p.depth};
}

void applyStageTrialParams(TrialSpec& spec, const learning::TrialParams& stage) {
  spec.duration = stage.duration;
  spec.schedule.removalDistance = stage.removalDistance;
  spec.schedule.reachTolerance = stage.reachTolerance;
  spec.schedule.settleSpeed = stage.settleSpeed;
  spec.schedule.settleTime = stage.settleTime;
  spec.schedule.settleEndsLast = stage.settleEndsLast;
}

ArmAngles clampToJointRanges(const std::array<double, 3>& goal, const ArmParameters& arm) {
  ArmAngles g;
  for (int j = 0; j < 3; ++j) g[j] = std::clamp(goal[j], arm.range[j].low, arm.range[j].high);
  return g;
}

TrialRecord SimulatedStageWorld::run(const learning::TrialParams& stage, const std::string& object,
                                     const learning::Location& at,
                                     const std::array<double, 3>& goal,
                                     std::vector<ArmAngles> perturbations,
                                     bool stopAtFullTouch) {
  TrialSpec spec = trial_;
  applyStageTrialParams(spec, stage);
  spec.stopAtFullTouch = stopAtFullTouch;
  spec.object = object;
  spec.at = {at.x, at.y};
  spec.schedule.goal = clampToJointRanges(goal, spec.world.arm);
  spec.schedule.perturbations = std::move(perturbations);
  TrialRecord record = runTrial(spec);
  ++trials_;
  if (!record.outcome.failure.empty()) ++failures_;
  if (!record.outcome.fallbackReason.empty()) ++fallbacks_;
  return record;
}

namespace {

/// The simple program a trial's winning tactile class stands for, if it is a rich one.
std::optional<SimpleProgram> richClassOf(const TrialRecord& r) {
  switch (r.outcome.tactile.winner) {
    case TactileClass::Grasp: return SimpleProgram::Grasp;
    case TactileClass::Slap: return SimpleProgram::Slap;
    case TactileClass::Punch: return SimpleProgram::Punch;
    default: return std::nullopt;
  }
}

learning::ReachResult reachResultOf(const TrialRecord& r) {
  learning::ReachResult out;
  out.failed = !r.outcome.failure.empty();
  out.simulation = {r.outcome.failure, r.outcome.fallbackReason};
  out.touched = r.outcome.firstContactTime >= 0;
  out.touchScore = r.outcome.tactile.touchScore;
  const int best = r.outcome.tactile.bestTouchSample;
  if (best >= 0 && best < static_cast<int>(r.samples.size())) out.bestTouchAngles = r.samples[best].q;
  return out;
}

}  // namespace

learning::ReachResult SimulatedStageWorld::reach(const learning::Location& at,
                                                 const std::string& object,
                                                 const std::array<double, 3>& goal) {
  return reachResultOf(run(stages_.reach, object, at, goal, {}, /*stopAtFullTouch=*/true));
}

learning::ReachResult SimulatedStageWorld::plainReach(const learning::Location& at,
                                                      const std::string& object,
                                                      const std::array<double, 3>& goal) {
  const TrialRecord r = run(stages_.reach, object, at, goal, {}, /*stopAtFullTouch=*/false);
  learning::ReachResult out = reachResultOf(r);
  out.richClass = richClassOf(r);  // as simpleAction: the caller reads `failed` first
  return out;
}

learning::SimpleResult SimulatedStageWorld::simpleAction(const learning::Location& at,
                                                         const std::string& object,
                                                         const std::array<double, 3>& goal,
                                                         const std::array<double, 3>& delta) {
  const TrialRecord r = run(stages_.simple, object, at, goal, {delta});
  learning::SimpleResult out;
  out.failed = !r.outcome.failure.empty();
  out.simulation = {r.outcome.failure, r.outcome.fallbackReason};
  out.touched = r.outcome.firstContactTime >= 0;
  out.perturbationsEnded = static_cast<int>(r.outcome.switchTimes.size());
  out.richClass = richClassOf(r);
  if (out.richClass) out.score = r.outcome.tactile.score;
  return out;
}

learning::CausativeResult SimulatedStageWorld::causativeAction(
    const learning::Location& at, const std::string& object, const std::array<double, 3>& goal,
    const std::array<double, 3>& delta1, const std::array<double, 3>& delta2) {
  const TrialRecord r = run(stages_.causative, object, at, goal, {delta1, delta2});
  learning::CausativeResult out;
  out.failed = !r.outcome.failure.empty();
  out.simulation = {r.outcome.failure, r.outcome.fallbackReason};
  out.perturbationsEnded = static_cast<int>(r.outcome.switchTimes.size());
  if (r.outcome.event.event) {
    switch (*r.outcome.event.event) {
      case ObjectEvent::Bend: out.event = CausativeAction::Bend; break;
      case ObjectEvent::Open: out.event = CausativeAction::Open; break;
      case ObjectEvent::Squash: out.event = CausativeAction::Squash; break;
    }
    out.score = r.outcome.event.score;
  }
  return out;
}

SimulatedWorlds::SimulatedWorlds(int count, const StageTrials& stages) {
  for (int k = 0; k < count; ++k) {
    owned_.push_back(std::make_unique<SimulatedStageWorld>(TrialSpec{}, stages));
    pointers_.push_back(owned_.back().get());
  }
}

int SimulatedWorlds::sum(int (SimulatedStageWorld::*count)() const) const {
  int n = 0;
  for (const auto& w : owned_) n += ((*w).*count)();
  return n;
}

int SimulatedWorlds::trialCount() const { return sum(&SimulatedStageWorld::trialCount); }
int SimulatedWorlds::failureCount() const { return sum(&SimulatedStageWorld::failureCount); }
int SimulatedWorlds::fallbackCount() const { return sum(&SimulatedStageWorld::fallbackCount); }

}  // namespace causact
