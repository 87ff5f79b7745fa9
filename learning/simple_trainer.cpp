#include "learning/simple_trainer.h"

#include <algorithm>
#include <stdexcept>

#include "learning/motor_programs.h"
#include "learning/random_draws.h"
#include "learning/replay_training.h"
#include "learning/trial_batches.h"

namespace causact::learning {
namespace {

const char* enabledName(EnabledNetwork e) {
  return e == EnabledNetwork::CausativeAction ? "causative" : "simple";
}

void fillSimpleOutcome(TrialRecord& r, const SimpleResult& res, SimpleProgram program) {
  r.failed = res.failed;
  r.simulation = res.simulation;
  r.score = res.score;
  r.outcome = res.failed ? "failed" : res.richClass ? getName(*res.richClass)
                                    : res.touched ? "touch" : "none";
  r.success = !res.failed && res.richClass && *res.richClass == program;
  r.perturbationsEnded = res.perturbationsEnded;
}

}  // namespace

Eigen::Vector3d scaleGoal(const std::array<double, 3>& goal, const JointRanges& g) {
  Eigen::Vector3d x;
  for (int j = 0; j < 3; ++j) x[j] = 2.0 * (goal[j] - g.lo[j]) / (g.hi[j] - g.lo[j]) - 1.0;
  return x;
}

SimpleActionNetwork::SimpleActionNetwork(Cascade cascade, JointRanges goalRanges)
    : cascade_(std::move(cascade)), goalRanges_(goalRanges) {
  if (cascade_.getContextSize() != 6 || cascade_.getComponentCount() != 3)
    throw std::invalid_argument("SimpleActionNetwork: the cascade must map 6 context units to 3 components");
  for (int j = 0; j < 3; ++j)
    if (!(goalRanges_.hi[j] > goalRanges_.lo[j]))
      throw std::invalid_argument("SimpleActionNetwork: empty goal range");
}

Eigen::VectorXd SimpleActionNetwork::makeContext(const std::array<double, 3>& goal,
                                                 SimpleProgram program) const {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(6);
  c.head<3>() = scaleGoal(goal, goalRanges_);
  c[3 + static_cast<int>(program)] = 1.0;
  return c;
}

std::array<double, 3> SimpleActionNetwork::calcPerturbation(const std::array<double, 3>& goal,
                                                            SimpleProgram program) const {
  const CascadeSelection s = cascade_.calcSelection(makeContext(goal, program));
  return {s.values[0], s.values[1], s.values[2]};
}

SimpleActionNetwork makeSimpleActionNetwork(const SimpleConfig& c, std::mt19937_64& rng) {
  CascadeParams p;
  p.contextSize = 6;
  p.hidden = c.hidden;
  p.initRange = c.initRange;
  for (int j = 0; j < 3; ++j)
    p.components.push_back({c.perturbation.lo[j], c.perturbation.hi[j], c.code.buckets,
                            c.code.peak, c.code.flank});
  return {Cascade(p, rng), c.goalRanges};
}

SimpleTrainerState makeSimpleTrainerState(const SimpleConfig& c, std::uint64_t seed) {
  SimpleTrainerState s{SimpleActionNetwork{}, ReplayStore(c.replay.storeCapacity, c.replay.balancedStore), 0, 0,
                       std::mt19937_64(seed), {}, 0};
  s.network = makeSimpleActionNetwork(c, s.rng);
  return s;
}

SimpleTrialPlan planSimpleTrial(const SimpleConfig& c, SimpleTrainerState& s,
                                const ReachNetwork& reach, StageWorld& world,
                                const std::vector<Location>& seen) {
  if (seen.empty()) throw std::invalid_argument("planSimpleTrial: no seen locations");
  SimpleTrialPlan plan;
  TrialRecord& r = plan.record;
  r.trial = s.trial + s.probeTrials;
  r.threshold = c.replay.threshold.calcThreshold(s.trial);
  plan.seenCount = seen.size();
  TrialStart start = startTrial(s.probes, seen.size(), s.rng);
  plan.probe = std::move(start.probe);
  plan.seenIndex = start.seenIndex;
  const bool probing = plan.probe.has_value();
  if (probing && (plan.probe->request < 0 || plan.probe->request > 2 ||
                  plan.probe->perturbation.size() != 3))
    throw std::invalid_argument("planSimpleTrial: a probe does not fit the programs or Δ");
  r.probe = probing;
  r.noise = probing ? 0.0 : c.replay.noise.calcAmplitude(s.noiseStep);
  plan.at = jitterLocation(seen[plan.seenIndex], c.placementJitter, s.rng);
  plan.program = static_cast<SimpleProgram>(probing ? plan.probe->request
                                                     : static_cast<int>(drawIndex(s.rng, 3)));
  r.location = plan.at.name;
  r.x = plan.at.x;
  r.y = plan.at.y;
  r.request = getName(plan.program);
  // the requested program wins the competition; its enable signal picks the network
  const MotorProgramSelection sel =
      selectMotorProgram(makeMotorProgramInput(toMotorProgram(plan.program)));
  r.enabled = enabledName(sel.enabled);

  r.goal = reach.calcGoal(world.perceive(plan.at, c.object));
  if (probing) {
    const std::vector<double>& d = plan.probe->perturbation;
    plan.delta = {d[0], d[1], d[2]};
    ++s.probeTrials;
  } else {
    const Eigen::VectorXd context = s.network.makeContext(r.goal, plan.program);
    const CascadeSelection pick = s.network.getCascade().calcSelection(context, r.noise, s.rng);
    plan.delta = {pick.values[0], pick.values[1], pick.values[2]};
    countPlannedTrial(c.replay, s.trial, s.noiseStep);
  }
  r.perturbation.assign(plan.delta.begin(), plan.delta.end());
  return plan;
}

namespace {

/// After a sweep probe (ProbeParams::sweep): the next one, or, when every seen location has
/// been tried, the items of the swept Δ and class scaled by their coverage.
void continueSweep(const ProbeParams& p, SimpleTrainerState& s, const LocationProbe& probe,
                   const SimpleResult& res) {
  const bool recurred = !res.failed && res.richClass &&
                        static_cast<int>(*res.richClass) == probe.request;
  const int k = probe.recurred + (recurred ? 1 : 0);
  if (auto next = makeSweepProbe(probe, probe.location, probe.tried.size(), probe.request,
                                 probe.perturbation, k, s.rng)) {
    s.probes.push_back(std::move(*next));
    return;
  }
  Eigen::VectorXd delta(3);
  delta << probe.perturbation[0], probe.perturbation[1], probe.perturbation[2];
  auto swept = [&](const ReplayItem& item) {
    return item.group % 3 == probe.request && item.target == delta;
  };
  std::vector<int> groups;
  s.store.updateItems([&](ReplayItem& item) {
    if (!swept(item)) return;
    item.coverage = k;
    groups.push_back(item.group);
  });
  // within each (location, class) group, an item weighs (1 − w) + w · k / (largest k there)
  std::sort(groups.begin(), groups.end());
  groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
  for (int g : groups) {
    int most = 0;
    for (const ReplayItem& item : s.store)
      if (item.group == g) most = std::max(most, item.coverage);
    s.store.updateItems([&](ReplayItem& item) {
      if (item.group == g && item.coverage > 0)
        item.weight = (1.0 - p.coverageWeight) + p.coverageWeight * item.coverage / most;
    });
  }
}

}  // namespace

TrialRecord learnFromSimpleTrial(const SimpleConfig& c, SimpleTrainerState& s,
                                 const SimpleTrialPlan& plan, const SimpleResult& res) {
  TrialRecord r = plan.record;
  fillSimpleOutcome(r, res, plan.program);
  using SweepLogging = ProbeParams::SweepLogging;
  const bool sweeping = plan.probe && plan.probe->sweep;
  const bool mayLog =
      !sweeping || c.probes.sweepLogs == SweepLogging::All ||
      (c.probes.sweepLogs == SweepLogging::SweptClass && res.richClass &&
       static_cast<int>(*res.richClass) == plan.probe->request);
  const bool confirming = plan.probe && !plan.probe->pendingGoal.empty();
  if (mayLog && !res.failed && res.richClass && res.score >= r.threshold) {
    const std::string name = getName(*res.richClass);
    const int cls = static_cast<int>(*res.richClass);
    if (!plan.probe && c.probes.confirms(name)) {
      // nothing is logged until the same Δ produces the class again here
      s.probes.push_back(makeConfirmProbe(plan.seenIndex, plan.seenCount, c.probes.chain, cls,
                                          r.perturbation,
                                          std::vector<double>(r.goal.begin(), r.goal.end()),
                                          res.score));
      r.storeSize = s.store.size();
      return r;
    }
    // the item maps the goal plus the class that *occurred* onto the perturbation applied
    Eigen::VectorXd target(3);
    target << plan.delta[0], plan.delta[1], plan.delta[2];
    const bool confirmed = confirming && cls == plan.probe->request;
    if (confirmed) {  // the explored item that waited, logged as it would have been
      const std::vector<double>& g = plan.probe->pendingGoal;
      ReplayItem pending{s.network.makeContext({g[0], g[1], g[2]}, *res.richClass), target,
                         plan.probe->pendingScore, makeStoreGroup(plan.seenIndex, cls)};
      logAndRetrain(s.network.updCascade(), s.store, std::move(pending), c.replay, s.rng,
                    s.noiseStep);
    }
    ReplayItem item{s.network.makeContext(r.goal, *res.richClass), target, res.score,
                    makeStoreGroup(plan.seenIndex, cls)};
    if (plan.probe)  // the last 3 context units are the class
      logProbeAndRetrain(s.network.updCascade(), s.store, std::move(item), c.replay,
                         c.probes.inPlace, 3, s.rng);
    else
      logAndRetrain(s.network.updCascade(), s.store, std::move(item), c.replay, s.rng,
                    s.noiseStep);
    r.logged = true;
    // a confirmed item goes on as an explored one; another class from a confirmation stops,
    // as does anything a sweep's trial logs
    const bool asExplored = !plan.probe || confirmed;
    const bool mayFollow = confirming ? confirmed : !(plan.probe && plan.probe->sweep);
    if (asExplored && c.probes.sweeps(name)) {
      if (auto next = makeSweepProbe(std::nullopt, plan.seenIndex, plan.seenCount, cls,
                                     r.perturbation, 1, s.rng))
        s.probes.push_back(std::move(*next));
    } else if (mayFollow && c.probes.covers(name) && !c.probes.sweeps(name)) {
      if (auto next = makeFollowUpProbe(asExplored ? std::nullopt : plan.probe, plan.seenIndex,
                                        plan.seenCount, c.probes.chain, cls, r.perturbation,
                                        s.rng))
        s.probes.push_back(std::move(*next));
    }
  }
  if (plan.probe && plan.probe->sweep) continueSweep(c.probes, s, *plan.probe, res);
  r.storeSize = s.store.size();
  return r;
}

TrialRecord runSimpleTrial(const SimpleConfig& c, SimpleTrainerState& s, const ReachNetwork& reach,
                           StageWorld& world, const std::vector<Location>& seen) {
  const SimpleTrialPlan plan = planSimpleTrial(c, s, reach, world, seen);
  return learnFromSimpleTrial(
      c, s, plan, world.simpleAction(plan.at, c.object, plan.record.goal, plan.delta));
}

std::vector<TrialRecord> trainSimple(const SimpleConfig& c, SimpleTrainerState& s,
                                     const ReachNetwork& reach,
                                     const std::vector<StageWorld*>& worlds,
                                     const std::vector<Location>& seen, int trials,
                                     const BatchDone& batchDone) {
  if (worlds.empty()) throw std::invalid_argument("trainSimple: no world");
  const int explored = s.trial;
  return runTrialBatchesWhile<SimpleTrialPlan, SimpleResult>(
      [&] { return s.trial - explored < trials; }, c.replay.trialsPerUpdate, worlds,
      [&](StageWorld& w) { return planSimpleTrial(c, s, reach, w, seen); },
      [&](const SimpleTrialPlan& p, StageWorld& w) {
        return w.simpleAction(p.at, c.object, p.record.goal, p.delta);
      },
      [&](const SimpleTrialPlan& p, const SimpleResult& r) {
        return learnFromSimpleTrial(c, s, p, r);
      },
      batchDone);
}

std::vector<TrialRecord> trainSimple(const SimpleConfig& c, SimpleTrainerState& s,
                                     const ReachNetwork& reach, StageWorld& world,
                                     const std::vector<Location>& seen, int trials) {
  return trainSimple(c, s, reach, std::vector<StageWorld*>{&world}, seen, trials);
}

TrialRecord runSimpleEvaluationTrial(const ReachNetwork& reach, const SimpleActionNetwork& simple,
                                     const std::string& object, StageWorld& world,
                                     const Location& at, SimpleProgram program) {
  TrialRecord r;
  r.location = at.name;
  r.x = at.x;
  r.y = at.y;
  r.request = getName(program);
  r.enabled = enabledName(
      selectMotorProgram(makeMotorProgramInput(toMotorProgram(program))).enabled);
  r.goal = reach.calcGoal(world.perceive(at, object));
  const std::array<double, 3> delta = simple.calcPerturbation(r.goal, program);
  r.perturbation.assign(delta.begin(), delta.end());
  fillSimpleOutcome(r, world.simpleAction(at, object, r.goal, delta), program);
  return r;
}

double evaluateSimple(const ReachNetwork& reach, const SimpleActionNetwork& simple,
                      const std::string& object, StageWorld& world,
                      const std::vector<Location>& locations, int trialsPerProgram) {
  int n = 0, ok = 0;
  for (const auto& at : locations)
    for (int p = 0; p < 3; ++p)
      for (int k = 0; k < trialsPerProgram; ++k, ++n)
        ok += runSimpleEvaluationTrial(reach, simple, object, world, at,
                                       static_cast<SimpleProgram>(p)).success ? 1 : 0;
  return n ? static_cast<double>(ok) / n : 0.0;
}

}  // namespace causact::learning
