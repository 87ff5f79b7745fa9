// Algorithm 1 on an analytic fake world: the touch rate improves; runs are reproducible.
#include "learning/reach_trainer.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "fake_worlds.h"

using namespace causact::learning;
using causact::learning::testing::FakeWorld;

namespace {

ReachConfig testConfig() {
  ReachConfig c;
  c.trials = 600;
  c.replay.noise.initial = 1.0;
  c.replay.noise.annealSteps = 400;
  c.replay.threshold = {0.0, 0.2, 400};
  c.replay.learningRate = 0.5;
  c.replay.epochsPerRetrain = 5;
  return c;
}

std::vector<Location> gridLocations() {
  std::vector<Location> v;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) v.push_back({"g", 0.27 + 0.05 * i, -0.27 + 0.108 * j});
  return v;
}

}  // namespace

TEST(ReachTrainer, FakeWorldTouchRateImproves) {
  const ReachConfig c = testConfig();
  FakeWorld world;
  ReachTrainerState s = makeReachTrainerState(c, 1);
  const double before = evaluateReach(s.network, c.object, world, gridLocations());
  const auto curve = trainReach(c, s, world, c.trials);
  ASSERT_EQ(curve.size(), 600u);
  const double first = calcSuccessRate(curve, 0, 100), last = calcSuccessRate(curve, 500, 600);
  const double after = evaluateReach(s.network, c.object, world, gridLocations());
  EXPECT_GT(last, first + 0.4) << "first " << first << " last " << last;
  EXPECT_GE(after, 0.9) << "before " << before;
  EXPECT_EQ(curve.back().noise, 0.0);
  EXPECT_DOUBLE_EQ(curve.back().threshold, 0.2);
  EXPECT_LE(curve.back().storeSize, 200u);
  for (const auto& r : curve) {
    if (r.logged) {
      EXPECT_GE(r.score, r.threshold);
    }
    if (!r.success) {
      EXPECT_FALSE(r.logged);
    }
  }
}

TEST(ReachTrainer, SameSeedSameCurve) {
  ReachConfig c = testConfig();
  c.trials = 150;
  FakeWorld w1, w2, w3;
  ReachTrainerState a = makeReachTrainerState(c, 77), b = makeReachTrainerState(c, 77),
                    d = makeReachTrainerState(c, 78);
  const auto ca = trainReach(c, a, w1, c.trials);
  const auto cb = trainReach(c, b, w2, c.trials);
  const auto cd = trainReach(c, d, w3, c.trials);
  EXPECT_EQ(ca, cb);
  EXPECT_EQ(a, b);
  EXPECT_NE(ca, cd);
}

TEST(ReachTrainer, NoTouchLogsNothing) {
  ReachConfig c = testConfig();
  FakeWorld world;
  world.touchTolerance = 0.0;
  ReachTrainerState s = makeReachTrainerState(c, 3);
  const ReachNetwork start = s.network;
  const auto curve = trainReach(c, s, world, 20);
  EXPECT_EQ(s.store.size(), 0u);
  EXPECT_EQ(s.network, start);
  EXPECT_EQ(curve[19].trial, 19);
}

TEST(ReachTrainer, LoggedItemClockAnnealsOnlyWhenItemsAreLogged) {
  ReachConfig c = testConfig();
  c.replay.noise.clock = AnnealClock::LoggedItem;  // Algorithm 1: noise reduced per logged item
  FakeWorld never;
  never.touchTolerance = 0.0;
  ReachTrainerState s = makeReachTrainerState(c, 3);
  const auto idle = trainReach(c, s, never, 30);
  EXPECT_EQ(idle.back().noise, c.replay.noise.initial);
  EXPECT_EQ(s.noiseStep, 0);
  FakeWorld world;
  const auto busy = trainReach(c, s, world, 200);
  int logged = 0;
  for (const auto& r : busy) logged += r.logged ? 1 : 0;
  EXPECT_EQ(s.noiseStep, logged);
  EXPECT_LT(busy.back().noise, c.replay.noise.initial);
}

/// The same stage trained from `seed` on one world and on two: each run's records, final
/// state and worlds.
struct OneWorldAndTwo {
  FakeWorld one, first, second;
  std::vector<TrialRecord> serial, parallel;
  ReachTrainerState serialState, parallelState;
  OneWorldAndTwo(const ReachConfig& c, std::uint64_t seed)
      : serialState(makeReachTrainerState(c, seed)), parallelState(makeReachTrainerState(c, seed)) {
    serial = trainReach(c, serialState, std::vector<StageWorld*>{&one}, c.trials);
    parallel = trainReach(c, parallelState, std::vector<StageWorld*>{&first, &second}, c.trials);
  }
};

TEST(ReachTrainer, BatchesGiveTheSameRecordsOnOneWorldOrTwo) {
  ReachConfig c = testConfig();
  c.trials = 120;
  c.replay.trialsPerUpdate = 2;
  const OneWorldAndTwo r(c, 5);
  EXPECT_EQ(r.serial, r.parallel);
  EXPECT_EQ(r.serialState, r.parallelState);
  EXPECT_GT(r.first.reachCalls, 0);
  EXPECT_GT(r.second.reachCalls, 0);  // both worlds ran trials
}

TEST(ReachTrainer, OneTrialPerUpdateIsThePapersLoop) {
  ReachConfig c = testConfig();
  c.trials = 80;
  FakeWorld w1, w2;
  ReachTrainerState a = makeReachTrainerState(c, 9), b = makeReachTrainerState(c, 9);
  const auto batched = trainReach(c, a, w1, c.trials);
  std::vector<TrialRecord> loop;
  for (int i = 0; i < c.trials; ++i) loop.push_back(runReachTrial(c, b, w2));
  EXPECT_EQ(batched, loop);
  EXPECT_EQ(a, b);
  // a batch of two differs once items are logged: its second trial used the network from
  // before the first's item
  c.trials = 400;
  ReachTrainerState e = makeReachTrainerState(c, 9), f = makeReachTrainerState(c, 9);
  FakeWorld w3, w4;
  const auto single = trainReach(c, e, w3, c.trials);
  c.replay.trialsPerUpdate = 2;
  const auto paired = trainReach(c, f, w4, c.trials);
  ASSERT_GT(single.back().storeSize, 0u);
  EXPECT_FALSE(single == paired);
}

TEST(ReachTrainer, TheNextTrialRunAlongsideGivesThePapersLoopExactly) {
  // one trial per update on two worlds: the next trial runs on the second world, planned as
  // if the current one logged nothing, and is kept only when it did not
  ReachConfig c = testConfig();
  c.trials = 400;
  c.checkTouchGoal = false;  // it counts reach calls, which the goal check's reaches add to
  const OneWorldAndTwo r(c, 9);
  EXPECT_EQ(r.serial, r.parallel);
  EXPECT_EQ(r.serialState, r.parallelState);
  ASSERT_GT(r.serial.back().storeSize, 20u);  // many trials learnt, so many were run again
  const int ran = r.first.reachCalls + r.second.reachCalls;
  EXPECT_EQ(r.one.reachCalls, c.trials);
  EXPECT_GT(ran, c.trials);                  // trials run alongside and dropped
  EXPECT_GT(r.second.reachCalls - (ran - c.trials), 100);  // and many kept
  // with the goal check (the default), whose plain reaches run on the trial's own world
  c.checkTouchGoal = true;
  const OneWorldAndTwo checked(c, 9);
  EXPECT_EQ(checked.serial, checked.parallel);
  EXPECT_EQ(checked.serialState, checked.parallelState);
  EXPECT_GT(checked.first.reachCalls + checked.second.reachCalls, ran);  // the checks ran
}

TEST(ReachTrainer, MissNoiseCountsTheRecentMissesNearThePercept) {
  MissNoiseParams p;
  p.amplitude = 0.3;
  p.window = 100;
  p.radius = 0.2;
  p.misses = 2;
  Eigen::VectorXd x(3);
  x << 0.5, -0.5, 0.0;
  const std::vector<ReachMiss> misses{
      {10, {0.5, -0.5, 0.25}},    // 0.25 away: outside the radius
      {150, {0.5, -0.5, 0.0}},    // at the percept, but 151 trials before 301: out of the window
      {250, {0.4, -0.4, 0.1}},    // √0.03 ≈ 0.173 away: counts
      {299, {0.5, -0.3, 0.0}},    // exactly at the radius: counts
      {301, {0.5, -0.5, 0.0}}};   // the trial itself, or later: not counted
  EXPECT_DOUBLE_EQ(calcMissNoise(p, misses, 301, x), 0.3);        // 250 and 299: the full amplitude
  EXPECT_DOUBLE_EQ(calcMissNoise(p, misses, 251, x), 0.3 * 0.5);  // 250 only (150 is 101 back)
  EXPECT_DOUBLE_EQ(calcMissNoise(p, misses, 200, x), 0.3 * 0.5);  // 150 only (10 is too far)
  p.misses = 4;
  EXPECT_DOUBLE_EQ(calcMissNoise(p, misses, 301, x), 0.3 * 0.5);  // 2 of 4: not 301 itself
  p.amplitude = 0;
  EXPECT_EQ(calcMissNoise(p, misses, 301, x), 0.0);
}

TEST(ReachTrainer, MissNoiseExploresWhereTheNetworkMissesAndIsThePapersLoopWhenOff) {
  // the touching goals of a fake world that the network cannot have learnt: every trial misses
  // at first, so the noise there stays at the miss amplitude once the schedule is below it
  ReachConfig c = testConfig();
  c.trials = 300;
  c.replay.noise.annealSteps = 100;
  FakeWorld never;
  never.touchTolerance = 0.0;
  ReachTrainerState off = makeReachTrainerState(c, 4);
  const auto plain = trainReach(c, off, never, c.trials);
  EXPECT_TRUE(off.misses.empty());  // off: the state never changes on a miss
  EXPECT_EQ(plain.back().noise, 0.0);
  c.missNoise.amplitude = 0.25;
  c.missNoise.window = 50;
  c.missNoise.radius = 3.0;  // the whole input space
  c.missNoise.misses = 5;
  ReachTrainerState on = makeReachTrainerState(c, 4);
  const auto explored = trainReach(c, on, never, c.trials);
  // every trial misses; it counts only if its noise was the schedule's, for 50 trials
  std::vector<int> counted;
  int raised = 0;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    EXPECT_EQ(explored[i].location, plain[i].location);  // the same draws: only the noise differs
    const int t = static_cast<int>(i);
    const auto inWindow = std::count_if(counted.begin(), counted.end(),
                                        [&](int m) { return m >= t - 50; });
    const double schedule = plain[i].noise;
    const double missNoise = 0.25 * std::min(1.0, inWindow / 5.0);
    EXPECT_DOUBLE_EQ(explored[i].noise, std::max(schedule, missNoise)) << i;
    if (missNoise > schedule) ++raised;
    else counted.push_back(t);
  }
  EXPECT_GT(raised, 100);  // the noise stayed up after the schedule's reached zero at trial 100
  EXPECT_GT(counted.back(), 150);  // and came back when the counted misses aged out
  ASSERT_FALSE(on.misses.empty());
  EXPECT_EQ(on.misses.back().trial, counted.back());
  for (const ReachMiss& m : on.misses) EXPECT_GE(m.trial, counted.back() - 50);
  // on a world where the network learns, the misses still make the loop the same on two worlds
  c.trials = 400;
  c.checkTouchGoal = false;
  c.missNoise.radius = 0.3;
  const OneWorldAndTwo r(c, 9);
  EXPECT_EQ(r.serial, r.parallel);
  EXPECT_EQ(r.serialState, r.parallelState);
  EXPECT_FALSE(r.serialState.misses.empty());
}

TEST(ReachTrainer, TheGoalCheckRefusesTouchesWhosePostureGivesARichClass) {
  // where a plain reach to every posture only touches, the check changes nothing; where it
  // punches, no touch is logged, and each such trial is labelled
  const ReachConfig checked = testConfig();
  ASSERT_TRUE(checked.checkTouchGoal);  // the default
  ReachConfig unchecked = checked;
  unchecked.checkTouchGoal = false;
  FakeWorld w1, w2;
  ReachTrainerState s1 = makeReachTrainerState(checked, 4), s2 = makeReachTrainerState(unchecked, 4);
  const auto a = trainReach(checked, s1, w1, checked.trials);
  const auto b = trainReach(unchecked, s2, w2, checked.trials);
  EXPECT_EQ(a, b);
  EXPECT_EQ(s1.network, s2.network);
  // a touch is checked only if it would be logged: its score at or above the threshold
  const auto loggable = [](const TrialRecord& r) { return r.success && r.score >= r.threshold; };
  const int touches = static_cast<int>(std::count_if(a.begin(), a.end(), loggable));
  const int weakTouches = static_cast<int>(std::count_if(
      a.begin(), a.end(), [&](const TrialRecord& r) { return r.success && !loggable(r); }));
  ASSERT_GT(touches, 20);
  ASSERT_GT(weakTouches, 5);
  EXPECT_EQ(w1.reachCalls, checked.trials + touches);  // one plain reach (FakeWorld: reach()) each
  EXPECT_EQ(w2.reachCalls, checked.trials);

  FakeWorld punching;
  punching.regions = {{SimpleProgram::Punch, {0.0, 0.0, 0.0}}};
  punching.regionRadius = 10.0;  // every Δ punches, Δ = 0 among them
  ReachTrainerState s3 = makeReachTrainerState(checked, 4);
  const auto p = trainReach(checked, s3, punching, checked.trials);
  int refused = 0, belowThreshold = 0;
  for (const TrialRecord& r : p) {
    EXPECT_FALSE(r.logged);
    if (r.success && r.score >= r.threshold) {
      EXPECT_EQ(r.outcome, "touch_goal_punch");
      ++refused;
    } else if (r.success) {
      EXPECT_EQ(r.outcome, "touch");  // below the threshold: not checked, and not logged
      ++belowThreshold;
    }
  }
  EXPECT_GT(refused, 20);
  EXPECT_GT(belowThreshold, 5);
  EXPECT_EQ(s3.store.size(), 0u);
}

/// A world whose plain reaches touch nothing on its left half (y > 0): there the posture of a
/// touch, reached without the trial's noisy goal beyond it, stops short of the object.
class WorldWithAGap : public FakeWorld {
 public:
  ReachResult plainReach(const Location& at, const std::string& object,
                         const std::array<double, 3>& goal) override {
    if (at.y > 0.0) {
      ++reachCalls;
      return {};
    }
    return FakeWorld::plainReach(at, object, goal);
  }
};

TEST(ReachTrainer, TheGoalCheckThatNeedsATouchRefusesPosturesThatTouchNothing) {
  ReachConfig c = testConfig();
  ASSERT_FALSE(c.checkNeedsTouch);  // the default: a posture that touches nothing is logged
  WorldWithAGap w1, w2;
  ReachTrainerState s1 = makeReachTrainerState(c, 5);
  const auto lenient = trainReach(c, s1, w1, c.trials);
  c.checkNeedsTouch = true;
  ReachTrainerState s2 = makeReachTrainerState(c, 5);
  const auto strict = trainReach(c, s2, w2, c.trials);
  int loggedLeft = 0, refusedLeft = 0, loggedRight = 0;
  for (const TrialRecord& r : lenient)
    if (r.logged && r.y > 0.0) ++loggedLeft;
  for (const TrialRecord& r : strict) {
    if (!r.success || r.score < r.threshold) continue;
    if (r.y > 0.0) {
      EXPECT_FALSE(r.logged);
      EXPECT_EQ(r.outcome, "touch_goal_none");
      ++refusedLeft;
    } else {
      EXPECT_TRUE(r.logged);
      EXPECT_EQ(r.outcome, "touch");
      ++loggedRight;
    }
  }
  EXPECT_GT(loggedLeft, 10);  // without the requirement the left's touches are logged
  EXPECT_GT(refusedLeft, 10);
  EXPECT_GT(loggedRight, 10);
}

TEST(ReachTrainer, EvaluationTrialNamesTheRichClassAPlainReachProduced) {
  // the evaluation's reach runs to the trial's end (StageWorld::plainReach) and reports the
  // class its Δ = 0 produced; success stays "touched"
  const ReachConfig c = testConfig();
  FakeWorld world;
  ReachTrainerState s = makeReachTrainerState(c, 1);
  trainReach(c, s, world, c.trials);
  const Location at = gridLocations()[14];
  TrialRecord r = runReachEvaluationTrial(s.network, c.object, world, at);
  ASSERT_TRUE(r.success);
  EXPECT_EQ(r.outcome, "touch");  // Δ = 0 lies in no class region of the default fake
  world.regions = {{SimpleProgram::Punch, {0.0, 0.0, 0.0}}};
  world.regionRadius = 10.0;  // every Δ punches, Δ = 0 among them
  r = runReachEvaluationTrial(s.network, c.object, world, at);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.outcome, "punch");
  world.touchTolerance = 0.0;  // nothing touches, so no class either
  r = runReachEvaluationTrial(s.network, c.object, world, at);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome, "none");
}
