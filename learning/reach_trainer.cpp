#include "learning/reach_trainer.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

#include "learning/motor_programs.h"
#include "learning/random_draws.h"
#include "learning/replay_training.h"
#include "learning/trial_batches.h"

namespace causact::learning {

ReachNetwork::ReachNetwork(Mlp net, PerceptRanges percept, JointRanges joints)
    : net_(std::move(net)), percept_(percept), joints_(joints) {
  const MlpShape s = net_.getShape();
  if (s.inputs != 3 || s.outputs != 3)
    throw std::invalid_argument("ReachNetwork: the network must map 3 inputs to 3 outputs");
  for (int j = 0; j < 3; ++j)
    if (!(percept_.hi[j] > percept_.lo[j]) || !(joints_.hi[j] > joints_.lo[j]))
      throw std::invalid_argument("ReachNetwork: empty percept or joint range");
}

Eigen::VectorXd ReachNetwork::makeInput(const Percept& p) const {
  const std::array<double, 3> v{p.centroidX, p.centroidY, p.depth};
  Eigen::VectorXd x(3);
  for (int j = 0; j < 3; ++j)
    x[j] = 2.0 * (v[j] - percept_.lo[j]) / (percept_.hi[j] - percept_.lo[j]) - 1.0;
  return x;
}

Eigen::VectorXd ReachNetwork::makeTarget(const std::array<double, 3>& angles) const {
  Eigen::VectorXd t(3);
  for (int j = 0; j < 3; ++j)
    t[j] = std::clamp((angles[j] - joints_.lo[j]) / (joints_.hi[j] - joints_.lo[j]), 0.0, 1.0);
  return t;
}

std::array<double, 3> ReachNetwork::toAngles(const Eigen::VectorXd& y) const {
  std::array<double, 3> a{};
  for (int j = 0; j < 3; ++j) a[j] = joints_.lo[j] + y[j] * (joints_.hi[j] - joints_.lo[j]);
  return a;
}

std::array<double, 3> ReachNetwork::calcGoal(const Percept& p) const {
  return toAngles(net_.calcOutput(makeInput(p)));
}

bool ReachNetwork::operator==(const ReachNetwork& o) const {
  return net_ == o.net_ && percept_.lo == o.percept_.lo && percept_.hi == o.percept_.hi &&
         joints_.lo == o.joints_.lo && joints_.hi == o.joints_.hi;
}

ReachNetwork makeReachNetwork(const ReachConfig& c, std::mt19937_64& rng) {
  return {Mlp({3, c.hidden, 3, OutputActivation::Sigmoid}, rng, c.initRange), c.percept, c.joints};
}

ReachTrainerState makeReachTrainerState(const ReachConfig& c, std::uint64_t seed) {
  ReachTrainerState s{ReachNetwork{}, ReplayStore(c.replay.storeCapacity, c.replay.balancedStore), 0, 0,
                      std::mt19937_64(seed), {}};
  s.network = makeReachNetwork(c, s.rng);
  return s;
}

double calcMissNoise(const MissNoiseParams& p, const std::vector<ReachMiss>& misses, int trial,
                     const Eigen::VectorXd& input) {
  if (p.amplitude <= 0) return 0.0;
  int near = 0;
  for (const ReachMiss& m : misses) {
    if (m.trial >= trial || m.trial < trial - p.window) continue;
    double d2 = 0;
    for (int j = 0; j < 3; ++j) d2 += (m.input[j] - input[j]) * (m.input[j] - input[j]);
    if (d2 <= p.radius * p.radius) ++near;
  }
  return p.amplitude * std::min(1.0, near / static_cast<double>(std::max(1, p.misses)));
}

ReachTrialPlan planReachTrial(const ReachConfig& c, ReachTrainerState& s, StageWorld& world) {
  ReachTrialPlan plan;
  TrialRecord& r = plan.record;
  r.trial = s.trial;
  r.request = "reach";
  r.threshold = c.replay.threshold.calcThreshold(s.trial);

  plan.at = world.randomReachableLocation(s.rng);
  r.location = plan.at.name;
  r.x = plan.at.x;
  r.y = plan.at.y;
  plan.percept = world.perceive(plan.at, c.object);
  const double scheduled = c.replay.noise.calcAmplitude(s.noiseStep);
  const double missNoise =
      calcMissNoise(c.missNoise, s.misses, s.trial, s.network.makeInput(plan.percept));
  plan.missNoiseRaised = missNoise > scheduled;
  r.noise = std::max(scheduled, missNoise);
  std::array<double, 3> goal = s.network.calcGoal(plan.percept);
  const JointRanges& jr = s.network.getJointRanges();
  for (int j = 0; j < 3; ++j) {
    const double half = r.noise * (jr.hi[j] - jr.lo[j]);
    // draw even at zero noise so the random sequence does not depend on the schedule
    const double n = drawUniform(s.rng, -half, half);
    goal[j] = r.noise > 0 ? reflectIntoRange(goal[j] + n, jr.lo[j], jr.hi[j]) : goal[j];
  }
  r.goal = goal;
  countPlannedTrial(c.replay, s.trial, s.noiseStep);
  return plan;
}

namespace {
/// Algorithm 1's logging condition before the goal check: a touch scoring at or above the
/// trial's threshold.
bool isLoggableTouch(const ReachResult& res, double threshold) {
  return res.touched && !res.failed && res.touchScore >= threshold;
}

/// Why the goal check refuses the touch, as its outcome label, or nullopt if it does not (or
/// did not run): the plain reach failed, gave a rich class or, if it must, touched nothing.
std::optional<std::string> goalCheckRefusal(const ReachConfig& c, const CheckedReach& checked) {
  if (!checked.goalCheck) return std::nullopt;
  const ReachResult& g = *checked.goalCheck;
  if (g.failed) return "touch_goal_failed";
  if (g.richClass) return std::string("touch_goal_") + getName(*g.richClass);
  if (c.checkNeedsTouch && !g.touched) return "touch_goal_none";
  return std::nullopt;
}
}  // namespace

CheckedReach reachAndCheck(const ReachConfig& c, StageWorld& world, const ReachTrialPlan& plan) {
  CheckedReach out{world.reach(plan.at, c.object, plan.record.goal), std::nullopt};
  if (c.checkTouchGoal && isLoggableTouch(out.reach, plan.record.threshold))
    out.goalCheck = world.plainReach(plan.at, c.object, out.reach.bestTouchAngles);
  return out;
}

TrialRecord learnFromReachTrial(const ReachConfig& c, ReachTrainerState& s,
                                const ReachTrialPlan& plan, const CheckedReach& checked) {
  const ReachResult& res = checked.reach;
  TrialRecord r = plan.record;
  r.failed = res.failed;
  r.simulation = res.simulation;
  r.success = res.touched && !res.failed;
  r.outcome = res.failed ? "failed" : res.touched ? "touch" : "none";
  // a touch whose posture, reached plainly, the goal check refuses is not logged
  const std::optional<std::string> refusal = goalCheckRefusal(c, checked);
  if (refusal) r.outcome = *refusal;
  r.score = res.touchScore;
  if (isLoggableTouch(res, r.threshold) && !refusal) {
    logAndRetrain(s.network.updNetwork(), s.store,
                  {s.network.makeInput(plan.percept), s.network.makeTarget(res.bestTouchAngles),
                   res.touchScore},
                  c.replay, s.rng, s.noiseStep);
    r.logged = true;
  }
  if (c.missNoise.amplitude > 0 && !plan.missNoiseRaised && (res.failed || !res.touched)) {
    const int oldest = r.trial - c.missNoise.window;
    s.misses.erase(std::remove_if(s.misses.begin(), s.misses.end(),
                                  [&](const ReachMiss& m) { return m.trial < oldest; }),
                   s.misses.end());
    const Eigen::VectorXd x = s.network.makeInput(plan.percept);
    s.misses.push_back({r.trial, {x[0], x[1], x[2]}});
  }
  r.storeSize = s.store.size();
  return r;
}

TrialRecord runReachTrial(const ReachConfig& c, ReachTrainerState& s, StageWorld& world) {
  const ReachTrialPlan plan = planReachTrial(c, s, world);
  return learnFromReachTrial(c, s, plan, reachAndCheck(c, world, plan));
}

std::vector<TrialRecord> trainReach(const ReachConfig& c, ReachTrainerState& s,
                                    const std::vector<StageWorld*>& worlds, int trials,
                                    const BatchDone& batchDone) {
  if (worlds.empty()) throw std::invalid_argument("trainReach: no world");
  auto plan = [&](StageWorld& w) { return planReachTrial(c, s, w); };
  auto act = [&](const ReachTrialPlan& p, StageWorld& w) { return reachAndCheck(c, w, p); };
  auto learn = [&](const ReachTrialPlan& p, const CheckedReach& r) {
    return learnFromReachTrial(c, s, p, r);
  };
  // one trial per update: the next trial runs alongside, kept when nothing was logged
  if (c.replay.trialsPerUpdate == 1)
    return runTrialsSpeculating<ReachTrialPlan, CheckedReach>(trials, s, worlds, plan, act, learn,
                                                             batchDone);
  return runTrialBatches<ReachTrialPlan, CheckedReach>(trials, c.replay.trialsPerUpdate, worlds,
                                                      plan, act, learn, batchDone);
}

std::vector<TrialRecord> trainReach(const ReachConfig& c, ReachTrainerState& s, StageWorld& world,
                                    int trials) {
  return trainReach(c, s, std::vector<StageWorld*>{&world}, trials);
}

TrialRecord runReachEvaluationTrial(const ReachNetwork& net, const std::string& object,
                                    StageWorld& world, const Location& at) {
  TrialRecord r;
  r.location = at.name;
  r.x = at.x;
  r.y = at.y;
  r.request = "reach";
  r.goal = net.calcGoal(world.perceive(at, object));
  // a plain reach to the trial's end, so that the outcome shows any rich class it produced
  const ReachResult res = world.plainReach(at, object, r.goal);
  r.failed = res.failed;
  r.simulation = res.simulation;
  r.success = res.touched && !res.failed;
  r.outcome = res.failed         ? "failed"
              : res.richClass    ? getName(*res.richClass)
              : res.touched      ? "touch"
                                 : "none";
  r.score = res.touchScore;
  return r;
}

double evaluateReach(const ReachNetwork& net, const std::string& object, StageWorld& world,
                     const std::vector<Location>& locations, int trialsPerLocation) {
  int n = 0, ok = 0;
  for (const auto& at : locations)
    for (int k = 0; k < trialsPerLocation; ++k, ++n)
      ok += runReachEvaluationTrial(net, object, world, at).success ? 1 : 0;
  return n ? static_cast<double>(ok) / n : 0.0;
}

}  // namespace causact::learning
