#include "learning/causative_trainer.h"

#include <algorithm>
#include <stdexcept>

#include "learning/motor_programs.h"
#include "learning/random_draws.h"
#include "learning/replay_training.h"
#include "learning/trial_batches.h"
#include "learning/simple_trainer.h"

namespace causact::learning {
namespace {

const char* enabledName(EnabledNetwork e) {
  return e == EnabledNetwork::CausativeAction ? "causative" : "simple";
}

void fillCausativeOutcome(TrialRecord& r, const CausativeResult& res, CausativeAction affords) {
  r.failed = res.failed;
  r.simulation = res.simulation;
  r.score = res.score;
  r.outcome = res.failed ? "failed" : res.event ? getName(*res.event) : "none";
  r.success = !res.failed && res.event && *res.event == affords;
  r.perturbationsEnded = res.perturbationsEnded;
}

}  // namespace

CausativeActionNetwork::CausativeActionNetwork(Cascade cascade, JointRanges goalRanges)
    : cascade_(std::move(cascade)), goalRanges_(goalRanges) {
  if (cascade_.getContextSize() != 6 || cascade_.getComponentCount() != 6)
    throw std::invalid_argument(
        "CausativeActionNetwork: the cascade must map 6 context units to 6 components");
  for (int j = 0; j < 3; ++j)
    if (!(goalRanges_.hi[j] > goalRanges_.lo[j]))
      throw std::invalid_argument("CausativeActionNetwork: empty goal range");
}

std::array<double, 3> CausativeActionNetwork::makePlanningInput(CausativeAction planned) {
  std::array<double, 3> u{};
  u[static_cast<int>(planned)] = 1.0;
  return u;
}

Eigen::VectorXd CausativeActionNetwork::makeContext(const std::array<double, 3>& goal,
                                                    const std::array<double, 3>& planning) const {
  Eigen::VectorXd c(6);
  c.head<3>() = scaleGoal(goal, goalRanges_);
  c.tail<3>() << planning[0], planning[1], planning[2];
  return c;
}

PerturbationPair CausativeActionNetwork::calcPerturbations(const std::array<double, 3>& goal,
                                                           CausativeAction planned) const {
  const auto v = cascade_.calcSelection(makeContext(goal, makePlanningInput(planned))).values;
  return {{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
}

CausativeActionNetwork makeCausativeActionNetwork(const CausativeConfig& c, std::mt19937_64& rng) {
  CascadeParams p;
  p.contextSize = 6;
  p.hidden = c.hidden;
  p.initRange = c.initRange;
  for (const PerturbationRanges* r : {&c.delta1, &c.delta2})
    for (int j = 0; j < 3; ++j)
      p.components.push_back({r->lo[j], r->hi[j], c.code.buckets, c.code.peak, c.code.flank});
  return {Cascade(p, rng), c.goalRanges};
}

CausativeTrainerState makeCausativeTrainerState(const CausativeConfig& c, std::uint64_t seed) {
  if (c.objects.empty()) throw std::invalid_argument("CausativeConfig: no objects");
  CausativeTrainerState s{CausativeActionNetwork{}, PlanActivationNetwork{},
                          ReplayStore(c.replay.storeCapacity, c.replay.balancedStore), 0, 0,
                          std::mt19937_64(seed), {}, 0};
  s.network = makeCausativeActionNetwork(c, s.rng);
  PlanActivationParams pp;
  pp.categories.clear();
  for (const auto& o : c.objects) pp.categories.push_back(o.name);
  pp.hidden = c.planHidden;
  pp.initRange = c.initRange;
  s.plan = PlanActivationNetwork(pp, s.rng);
  return s;
}

CausativeTrialPlan planCausativeTrial(const CausativeConfig& c, CausativeTrainerState& s,
                                      const ReachNetwork& reach, StageWorld& world,
                                      const std::vector<Location>& seen) {
  if (seen.empty()) throw std::invalid_argument("planCausativeTrial: no seen locations");
  if (c.objects.empty()) throw std::invalid_argument("planCausativeTrial: no objects");
  CausativeTrialPlan plan;
  TrialRecord& r = plan.record;
  r.trial = s.trial + s.probeTrials;
  r.threshold = c.replay.threshold.calcThreshold(s.trial);
  plan.seenCount = seen.size();
  TrialStart start = startTrial(s.probes, seen.size(), s.rng);
  plan.probe = std::move(start.probe);
  plan.seenIndex = start.seenIndex;
  const bool probing = plan.probe.has_value();
  if (probing && (plan.probe->request < 0 ||
                  plan.probe->request >= static_cast<int>(c.objects.size()) ||
                  plan.probe->perturbation.size() != 6))
    throw std::invalid_argument("planCausativeTrial: a probe does not fit the objects or Δ1, Δ2");
  r.probe = probing;
  r.noise = probing ? 0.0 : c.replay.noise.calcAmplitude(s.noiseStep);
  plan.at = jitterLocation(seen[plan.seenIndex], c.placementJitter, s.rng);
  plan.objectIndex =
      probing ? plan.probe->request : static_cast<int>(drawIndex(s.rng, c.objects.size()));
  plan.object = c.objects[static_cast<std::size_t>(plan.objectIndex)];
  r.location = plan.at.name;
  r.x = plan.at.x;
  r.y = plan.at.y;
  r.request = plan.object.name;

  r.goal = reach.calcGoal(world.perceive(plan.at, plan.object.name));
  const ActionPlan actionPlan = s.plan.calcPlan(plan.object.name);
  // exploring: "cause" is activated experimentally and enables the causative network
  const MotorProgramSelection sel = selectMotorProgram(makeMotorProgramInput(MotorProgram::Cause));
  r.enabled = enabledName(sel.enabled);
  // the planned caused action is input from the start, before any event
  r.planningInput = CausativeActionNetwork::makePlanningInput(actionPlan.getPlannedAction());

  if (probing) {
    r.perturbation = plan.probe->perturbation;
    ++s.probeTrials;
  } else {
    const CascadeSelection pick =
        s.network.getCascade().calcSelection(s.network.makeContext(r.goal, r.planningInput),
                                             r.noise, s.rng);
    r.perturbation = pick.values;
    countPlannedTrial(c.replay, s.trial, s.noiseStep);
  }
  const std::vector<double>& v = r.perturbation;
  plan.delta1 = {v[0], v[1], v[2]};
  plan.delta2 = {v[3], v[4], v[5]};
  return plan;
}

TrialRecord learnFromCausativeTrial(const CausativeConfig& c, CausativeTrainerState& s,
                                    const CausativeTrialPlan& plan, const CausativeResult& res) {
  TrialRecord r = plan.record;
  fillCausativeOutcome(r, res, plan.object.affords);
  if (!res.failed && res.event) {
    const CausativeAction a = *res.event;
    if (res.score >= r.threshold) {
      Eigen::VectorXd target(6);
      for (int k = 0; k < 6; ++k) target[k] = r.perturbation[k];
      ReplayItem item{s.network.makeContext(r.goal, CausativeActionNetwork::makePlanningInput(a)),
                      target, res.score,
                      makeStoreGroup(plan.seenIndex, static_cast<int>(a))};
      if (plan.probe)  // the last 3 context units are the event's planning unit
        logProbeAndRetrain(s.network.updCascade(), s.store, std::move(item), c.replay,
                           c.probes.inPlace, 3, s.rng);
      else
        logAndRetrain(s.network.updCascade(), s.store, std::move(item), c.replay, s.rng,
                      s.noiseStep);
      r.logged = true;
      if (c.probes.covers(plan.object.name))
        if (auto next = makeFollowUpProbe(plan.probe, plan.seenIndex, plan.seenCount,
                                          c.probes.chain, plan.objectIndex, r.perturbation,
                                          s.rng))
          s.probes.push_back(std::move(*next));
    }
    // the category present when a occurred → [cause, a]
    s.plan.learn(plan.object.name, a, c.planLearningRate, 1.0, c.planStepsPerEvent);
  }
  r.storeSize = s.store.size();
  return r;
}

TrialRecord runCausativeTrial(const CausativeConfig& c, CausativeTrainerState& s,
                              const ReachNetwork& reach, StageWorld& world,
                              const std::vector<Location>& seen) {
  const CausativeTrialPlan plan = planCausativeTrial(c, s, reach, world, seen);
  return learnFromCausativeTrial(
      c, s, plan,
      world.causativeAction(plan.at, plan.object.name, plan.record.goal, plan.delta1, plan.delta2));
}

std::vector<TrialRecord> trainCausative(const CausativeConfig& c, CausativeTrainerState& s,
                                        const ReachNetwork& reach,
                                        const std::vector<StageWorld*>& worlds,
                                        const std::vector<Location>& seen, int trials,
                                        const BatchDone& batchDone) {
  if (worlds.empty()) throw std::invalid_argument("trainCausative: no world");
  const int explored = s.trial;
  return runTrialBatchesWhile<CausativeTrialPlan, CausativeResult>(
      [&] { return s.trial - explored < trials; }, c.replay.trialsPerUpdate, worlds,
      [&](StageWorld& w) { return planCausativeTrial(c, s, reach, w, seen); },
      [&](const CausativeTrialPlan& p, StageWorld& w) {
        return w.causativeAction(p.at, p.object.name, p.record.goal, p.delta1, p.delta2);
      },
      [&](const CausativeTrialPlan& p, const CausativeResult& r) {
        return learnFromCausativeTrial(c, s, p, r);
      },
      batchDone);
}

std::vector<TrialRecord> trainCausative(const CausativeConfig& c, CausativeTrainerState& s,
                                        const ReachNetwork& reach, StageWorld& world,
                                        const std::vector<Location>& seen, int trials) {
  return trainCausative(c, s, reach, std::vector<StageWorld*>{&world}, seen, trials);
}

TrialRecord runCausativeEvaluationTrial(const ReachNetwork& reach,
                                        const CausativeActionNetwork& causative,
                                        const PlanActivationNetwork& planNet,
                                        const CausativeObject& object, StageWorld& world,
                                        const Location& at) {
  TrialRecord r;
  r.location = at.name;
  r.x = at.x;
  r.y = at.y;
  r.request = object.name;
  r.goal = reach.calcGoal(world.perceive(at, object.name));
  const ActionPlan plan = planNet.calcPlan(object.name);
  if (plan.steps[0] != PlanUnit::Cause) {
    r.enabled = "";
    r.outcome = "no-cause-plan";
    return r;
  }
  // executing the plan: its first step selects the motor program "cause"
  r.enabled = enabledName(selectMotorProgram(makeMotorProgramInput(MotorProgram::Cause)).enabled);
  const CausativeAction planned = plan.getPlannedAction();
  r.planningInput = CausativeActionNetwork::makePlanningInput(planned);
  const PerturbationPair d = causative.calcPerturbations(r.goal, planned);
  r.perturbation = {d.delta1[0], d.delta1[1], d.delta1[2], d.delta2[0], d.delta2[1], d.delta2[2]};
  fillCausativeOutcome(r, world.causativeAction(at, object.name, r.goal, d.delta1, d.delta2),
                       object.affords);
  return r;
}

double evaluateCausative(const ReachNetwork& reach, const CausativeActionNetwork& causative,
                         const PlanActivationNetwork& plan,
                         const std::vector<CausativeObject>& objects, StageWorld& world,
                         const std::vector<Location>& locations, int trialsPerObject) {
  int n = 0, ok = 0;
  for (const auto& at : locations)
    for (const auto& o : objects)
      for (int k = 0; k < trialsPerObject; ++k, ++n)
        ok += runCausativeEvaluationTrial(reach, causative, plan, o, world, at).success ? 1 : 0;
  return n ? static_cast<double>(ok) / n : 0.0;
}

}  // namespace causact::learning
