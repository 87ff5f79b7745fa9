// Algorithm 2 on an analytic fake world: the rate of the requested class improves.
#include "learning/simple_trainer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <cmath>

#include "fake_worlds.h"
#include "learning/causative_trainer.h"
#include "learning/motor_programs.h"

using namespace causact::learning;
using causact::learning::testing::checkJitteredPlacement;
using causact::learning::testing::FakeWorld;
using causact::learning::testing::seenLocations;

namespace {

SimpleConfig testConfig() {
  SimpleConfig c;
  c.trials = 800;
  c.replay.noise.initial = 1.0;
  c.replay.noise.annealSteps = 500;
  c.replay.threshold = {0.0, 0.2, 500};
  c.replay.learningRate = 0.3;
  c.replay.epochsPerRetrain = 2;
  c.probes = {};             // the paper's Algorithm 2; the probe tests set their own
  c.replay.fedJitter = 0.0;
  c.replay.balancedStore = false;
  return c;
}

/// The fake world, but at s4 (x 0.50 m) a Δ grasps only with its pitch at or below −0.3 rad
/// and at s1 (x 0.30 m) only above it, so no grasping Δ grasps at every seen location: some
/// at three of the four, others at two; and at s2 (x 0.35 m) a slap is a grasp, so chained
/// slap probes produce grasps there.
struct PatchyGraspWorld : FakeWorld {
  SimpleResult simpleAction(const Location& at, const std::string& object,
                            const std::array<double, 3>& goal,
                            const std::array<double, 3>& delta) override {
    SimpleResult r = FakeWorld::simpleAction(at, object, goal, delta);
    if (r.richClass == SimpleProgram::Grasp &&
        ((at.x > 0.48 && delta[1] > -0.3) || (at.x < 0.32 && delta[1] <= -0.3))) {
      r.richClass.reset();
      r.score = 0;
    }
    if (r.richClass == SimpleProgram::Slap && std::abs(at.x - 0.35) < 0.02)
      r.richClass = SimpleProgram::Grasp;
    return r;
  }
};

/// Index of the seen location named `name`, −1 if none is.
int indexOfSeen(const std::vector<Location>& seen, const std::string& name) {
  for (std::size_t i = 0; i < seen.size(); ++i)
    if (seen[i].name == name) return static_cast<int>(i);
  return -1;
}

ReachNetwork someReach() {
  std::mt19937_64 rng(5);
  return makeReachNetwork(ReachConfig{}, rng);
}

}  // namespace

TEST(SimpleTrainer, FakeWorldSuccessImproves) {
  const SimpleConfig c = testConfig();
  FakeWorld world;
  const ReachNetwork reach = someReach();
  SimpleTrainerState s = makeSimpleTrainerState(c, 2);
  const auto curve = trainSimple(c, s, reach, world, seenLocations(), c.trials);
  const double first = calcSuccessRate(curve, 0, 150), last = calcSuccessRate(curve, 650, 800);
  const double eval = evaluateSimple(reach, s.network, c.object, world, seenLocations());
  EXPECT_GT(last, first + 0.4) << "first " << first << " last " << last;
  EXPECT_GE(eval, 0.9);
  for (const auto& r : curve) {
    EXPECT_EQ(r.enabled, "simple");  // grasp/slap/punch enable the simple-action network
    EXPECT_EQ(r.perturbation.size(), 3u);
  }
}

TEST(SimpleTrainer, LogsTheClassThatOccurred) {
  SimpleConfig c = testConfig();
  FakeWorld world;
  const ReachNetwork reach = someReach();
  SimpleTrainerState s = makeSimpleTrainerState(c, 9);
  std::size_t checked = 0;
  for (int i = 0; i < 300; ++i) {
    const TrialRecord r = runSimpleTrial(c, s, reach, world, seenLocations());
    if (!r.logged) continue;
    const ReplayItem& it = s.store.at(s.store.size() - 1);
    // program one-hot of the logged item is the class that occurred, not the request
    int cls = 0;
    for (int k = 1; k < 3; ++k)
      if (it.input[3 + k] > it.input[3 + cls]) cls = k;
    EXPECT_EQ(r.outcome, getName(static_cast<SimpleProgram>(cls)));
    for (int j = 0; j < 3; ++j) EXPECT_EQ(it.target[j], r.perturbation[j]);
    // its group (a balanced store's stratum) is (seen location, class that occurred)
    const auto seen = seenLocations();
    const auto at = std::find_if(seen.begin(), seen.end(),
                                 [&](const Location& l) { return l.name == r.location; });
    ASSERT_NE(at, seen.end());
    EXPECT_EQ(it.group, static_cast<int>(at - seen.begin()) * 3 + cls);
    ++checked;
  }
  EXPECT_GT(checked, 5u);
}

TEST(SimpleTrainer, TheDefaultStoreIsBalancedAndTheOtherStagesKeepTheFifo) {
  EXPECT_TRUE(makeSimpleTrainerState(SimpleConfig{}, 1).store.isBalanced());
  EXPECT_FALSE(makeCausativeTrainerState(CausativeConfig{}, 1).store.isBalanced());
  EXPECT_FALSE(makeReachTrainerState(ReachConfig{}, 1).store.isBalanced());
}

TEST(SimpleTrainer, SameSeedSameCurve) {
  SimpleConfig c = testConfig();
  FakeWorld w1, w2;
  const ReachNetwork reach = someReach();
  SimpleTrainerState a = makeSimpleTrainerState(c, 4), b = makeSimpleTrainerState(c, 4);
  EXPECT_EQ(trainSimple(c, a, reach, w1, seenLocations(), 200),
            trainSimple(c, b, reach, w2, seenLocations(), 200));
  EXPECT_EQ(a, b);
}

TEST(SimpleTrainer, BatchesGiveTheSameRecordsOnOneWorldOrTwo) {
  SimpleConfig c = testConfig();
  c.replay.trialsPerUpdate = 2;
  FakeWorld a1, b1, b2;
  const ReachNetwork reach = someReach();
  SimpleTrainerState one = makeSimpleTrainerState(c, 4), two = makeSimpleTrainerState(c, 4);
  EXPECT_EQ(trainSimple(c, one, reach, std::vector<StageWorld*>{&a1}, seenLocations(), 120),
            trainSimple(c, two, reach, std::vector<StageWorld*>{&b1, &b2}, seenLocations(), 120));
  EXPECT_EQ(one, two);
}

TEST(SimpleTrainer, PlacementsAreSeenLocationsJitteredByAtMostPlacementJitter) {
  SimpleConfig c = testConfig();
  c.placementJitter = 0.01;
  FakeWorld world;
  const ReachNetwork reach = someReach();
  SimpleTrainerState s = makeSimpleTrainerState(c, 6);
  const auto seen = seenLocations();
  double largest = 0.0;
  for (int i = 0; i < 200; ++i) {
    const SimpleTrialPlan plan = planSimpleTrial(c, s, reach, world, seen);
    largest = std::max(largest, checkJitteredPlacement(plan.at, plan.record, seen, c.placementJitter));
  }
  // uniform over ±1 cm: the largest of 400 offsets is within 1 mm of the bound
  EXPECT_GT(largest, 0.9 * c.placementJitter);

  c.placementJitter = 0.0;
  for (int i = 0; i < 20; ++i) {
    const SimpleTrialPlan plan = planSimpleTrial(c, s, reach, world, seen);
    EXPECT_EQ(checkJitteredPlacement(plan.at, plan.record, seen, 0.0), 0.0);
  }
}

TEST(SimpleTrainer, ProbesTryTheLoggedDeltaAtAnotherSeenLocationWithoutNoise) {
  SimpleConfig c = testConfig();
  c.probes.chain = 2;
  FakeWorld world;
  const ReachNetwork reach = someReach();
  SimpleTrainerState s = makeSimpleTrainerState(c, 3);
  const auto seen = seenLocations();
  auto seenIndexOf = [&](const std::string& name) { return indexOfSeen(seen, name); };
  std::optional<TrialRecord> logged;   // the last logged trial, while its probes may follow
  std::vector<int> triedSinceExplored; // seen locations the current Δ was run at
  int probes = 0, chained = 0, explored = 0;
  for (int i = 0; i < 400; ++i) {
    const int trialBefore = s.trial, noiseBefore = s.noiseStep;
    const TrialRecord r = runSimpleTrial(c, s, reach, world, seen);
    EXPECT_EQ(r.trial, i);  // probes and explorations share one index
    ASSERT_GE(seenIndexOf(r.location), 0);
    if (r.probe) {
      ++probes;
      // only right after a logged trial, with its Δ, its class and no noise, elsewhere
      ASSERT_TRUE(logged.has_value()) << "trial " << i;
      EXPECT_EQ(r.perturbation, logged->perturbation);
      EXPECT_EQ(r.request, logged->outcome);
      EXPECT_EQ(r.noise, 0.0);
      for (int t : triedSinceExplored) EXPECT_NE(seenIndexOf(r.location), t);
      EXPECT_EQ(s.trial, trialBefore);  // the schedules' clock does not move
      EXPECT_EQ(s.noiseStep, noiseBefore);
      if (!triedSinceExplored.empty() && triedSinceExplored.size() > 1) ++chained;
      EXPECT_LE(triedSinceExplored.size(), 2u);  // chain 2: at most two probes per explored Δ
    } else {
      ++explored;
      EXPECT_EQ(s.trial, trialBefore + 1);
      EXPECT_TRUE(s.probes.empty() || r.logged);
      triedSinceExplored.clear();
    }
    triedSinceExplored.push_back(seenIndexOf(r.location));
    logged = r.logged ? std::optional<TrialRecord>(r) : std::nullopt;
    // a logged trial queues one probe while its chain lasts; none otherwise
    if (!r.logged) {
      EXPECT_TRUE(s.probes.empty());
    }
  }
  EXPECT_EQ(s.probeTrials, probes);
  EXPECT_GT(probes, 20);
  EXPECT_GT(chained, 3);
  EXPECT_GT(explored, 200);
}

using SweepLogging = ProbeParams::SweepLogging;

/// Trains with grasps swept (ProbeParams::sweep), their probe trials logging as `logs`
/// says, and checks each sweep's trials and every swept item's coverage and weight.
void checkSweptGrasps(SweepLogging logs) {
  SimpleConfig c = testConfig();
  c.probes.sweepLogs = logs;
  c.replay.trialsPerUpdate = 1;  // a sweep's probes are the trials right after its item
  c.replay.storeCapacity = 100000;  // nothing is dropped, so every item can be checked
  c.probes.chain = 2;
  c.probes.only = {"grasp", "slap"};  // grasps are swept, never chained
  c.probes.sweep = {"grasp"};
  c.probes.coverageWeight = 0.75;
  PatchyGraspWorld world;
  const ReachNetwork reach = someReach();
  SimpleTrainerState s = makeSimpleTrainerState(c, 6);
  const auto seen = seenLocations();
  const auto curve = trainSimple(c, s, reach, world, seen, 400);
  auto groupAt = [&](const std::string& name) {
    for (std::size_t i = 0; i < seen.size(); ++i)
      if (seen[i].name == name) return makeStoreGroup(i, 0);  // grasp
    ADD_FAILURE() << "not a seen location: " << name;
    return -1;
  };
  // every grasp item of an ended sweep: (Δ, group, score, the sweep's k)
  struct Expected {
    std::vector<double> delta;
    int group;
    double score;
    int k;
  };
  std::vector<Expected> expected;
  int sweeps = 0, partial = 0, slapProbesThatGrasped = 0, byProducts = 0;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    const TrialRecord& r = curve[i];
    if (r.probe && r.request == "slap" && r.outcome == "grasp" && r.logged) ++slapProbesThatGrasped;
    if (r.probe || !r.logged || r.outcome != "grasp") {
      // grasp probes come only in the sweeps, which the loop steps over
      if (r.probe) {
        EXPECT_NE(r.request, "grasp") << "trial " << r.trial;
      }
      continue;
    }
    if (i + seen.size() > curve.size()) break;  // its sweep may not have ended: not checked
    ++sweeps;
    std::vector<std::string> at{r.location};
    int k = 1;
    std::vector<std::pair<int, double>> items{{groupAt(r.location), r.score}};
    for (std::size_t j = 1; j < seen.size(); ++j) {
      const TrialRecord& p = curve[i + j];
      ASSERT_TRUE(p.probe) << "trial " << p.trial;
      EXPECT_EQ(p.request, "grasp");
      EXPECT_EQ(p.perturbation, r.perturbation);
      EXPECT_EQ(std::count(at.begin(), at.end(), p.location), 0);
      at.push_back(p.location);
      if (p.outcome == "grasp") ++k;
      if (logs == SweepLogging::Nothing) {
        EXPECT_FALSE(p.logged) << "trial " << p.trial;  // a sweep only measures coverage
      }
      if (logs == SweepLogging::SweptClass && p.outcome != "grasp") {
        EXPECT_FALSE(p.logged) << "trial " << p.trial;  // no by-product of another class
      }
      if (logs == SweepLogging::All && (p.outcome == "slap" || p.outcome == "punch") &&
          p.score >= p.threshold)
        ++byProducts;
      if (logs != SweepLogging::Nothing && p.outcome == "grasp") {
        EXPECT_EQ(p.logged, p.score >= p.threshold) << "trial " << p.trial;
      }
      if (p.outcome == "grasp" && p.logged) items.push_back({groupAt(p.location), p.score});
    }
    if (k > 1 && k < static_cast<int>(seen.size())) ++partial;
    for (const auto& [group, score] : items) expected.push_back({r.perturbation, group, score, k});
    i += seen.size() - 1;
  }
  EXPECT_GT(sweeps, 10);
  if (logs == SweepLogging::All) {
    EXPECT_GT(byProducts, 0);  // the world does give other classes in sweeps
  }
  EXPECT_GT(slapProbesThatGrasped, 0);  // and no chained grasp probe followed them
  EXPECT_GT(partial, 2);  // Δs grasp at two or three seen locations of the four
  ASSERT_FALSE(expected.empty());
  // each keeps its score and weighs 0.25 + 0.75 k / (the largest k in its group)
  std::map<int, int> most;
  for (const Expected& e : expected) most[e.group] = std::max(most[e.group], e.k);
  int belowOne = 0;
  for (const Expected& e : expected) {
    const Eigen::Vector3d d(e.delta[0], e.delta[1], e.delta[2]);
    const double weight = 0.25 + 0.75 * e.k / most[e.group];
    belowOne += weight < 1 ? 1 : 0;
    const bool found = std::any_of(s.store.begin(), s.store.end(), [&](const ReplayItem& item) {
      return item.group == e.group && item.target == d && item.score == e.score &&
             item.coverage == e.k && std::abs(item.weight - weight) < 1e-12;
    });
    EXPECT_TRUE(found) << "no grasp item of Δ az " << e.delta[0] << " in group " << e.group
                       << " with coverage " << e.k << " and weight " << weight;
  }
  EXPECT_GT(belowOne, 0);  // the formula is exercised, not only k = k_max
  for (const auto& [group, k] : most) EXPECT_LT(k, static_cast<int>(seen.size())) << group;
  // items no sweep weighed (slaps, punches, grasps whose sweep had not ended) weigh 1
  for (const ReplayItem& item : s.store)
    if (item.coverage == 0) {
      EXPECT_EQ(item.weight, 1.0);
    }
  // nothing is dropped: the store holds one item per logged trial
  EXPECT_EQ(s.store.size(), static_cast<std::size_t>(std::count_if(
                                curve.begin(), curve.end(), [](const TrialRecord& r) { return r.logged; })));
}

TEST(SimpleTrainer, SweptGraspsAreTriedEverywhereAndWeighedByWhereTheyRecurred) {
  checkSweptGrasps(SweepLogging::All);
}

TEST(SimpleTrainer, SweepsThatLogTheSweptClassLogNoOtherClass) {
  checkSweptGrasps(SweepLogging::SweptClass);
}

TEST(SimpleTrainer, SweepsThatDoNotLogOnlyWeighTheExploredItemTheyCameFrom) {
  checkSweptGrasps(SweepLogging::Nothing);
}

TEST(SimpleTrainer, ProbesComeOnTopOfTheExplorationTrialsAndChainZeroHasNone) {
  SimpleConfig c = testConfig();
  FakeWorld w1, w2;
  const ReachNetwork reach = someReach();
  SimpleTrainerState plain = makeSimpleTrainerState(c, 4);
  for (const auto& r : trainSimple(c, plain, reach, w1, seenLocations(), 200))
    EXPECT_FALSE(r.probe);
  EXPECT_EQ(plain.probeTrials, 0);
  c.probes.chain = 1;
  c.replay.trialsPerUpdate = 2;
  SimpleTrainerState s = makeSimpleTrainerState(c, 4);
  const auto curve = trainSimple(c, s, reach, w2, seenLocations(), 200);
  const auto probes = std::count_if(curve.begin(), curve.end(), [](const TrialRecord& r) { return r.probe; });
  EXPECT_EQ(static_cast<long>(curve.size()) - probes, 200);
  EXPECT_EQ(s.trial, 200);
  EXPECT_EQ(s.probeTrials, probes);
  EXPECT_GT(probes, 10);
}

TEST(SimpleTrainer, ProbesFollowOnlyTheClassesListed) {
  SimpleConfig c = testConfig();
  c.replay.trialsPerUpdate = 1;  // so a trial's probe, if any, is the very next trial
  c.probes.chain = 2;
  c.probes.only = {"grasp", "slap"};
  FakeWorld world;
  const ReachNetwork reach = someReach();
  SimpleTrainerState s = makeSimpleTrainerState(c, 4);
  const auto curve = trainSimple(c, s, reach, world, seenLocations(), 300);
  int probes = 0, loggedPunches = 0;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    if (curve[i].probe) {
      ++probes;
      EXPECT_NE(curve[i].request, "punch") << "trial " << curve[i].trial;
    } else if (curve[i].logged && curve[i].outcome == "punch") {
      ++loggedPunches;
      // an explored punch leads to no probe: the next trial is an exploration
      if (i + 1 < curve.size()) {
        EXPECT_FALSE(curve[i + 1].probe);
      }
    }
  }
  EXPECT_GT(probes, 10);
  EXPECT_GT(loggedPunches, 5);
}

namespace {

/// The fake world, but a grasp holds only at about half of the placements: where the
/// placement's millimetres fall one way (a Δ at the edge of its region, lost to a small move).
struct PlacementSensitiveGraspWorld : FakeWorld {
  SimpleResult simpleAction(const Location& at, const std::string& object,
                            const std::array<double, 3>& goal,
                            const std::array<double, 3>& delta) override {
    SimpleResult r = FakeWorld::simpleAction(at, object, goal, delta);
    if (r.richClass == SimpleProgram::Grasp && std::sin(1e4 * (at.x + at.y)) < 0) {
      r.richClass.reset();
      r.score = 0;
    }
    return r;
  }
};

}  // namespace

TEST(SimpleTrainer, ConfirmedGraspsAreLoggedOnlyWhenTheSameDeltaGraspsAgainThere) {
  SimpleConfig c = testConfig();
  c.placementJitter = 0.01;
  c.replay.storeCapacity = 5000;  // nothing is dropped, so every logged item can be counted
  c.probes.chain = 1;
  c.probes.only = {"grasp"};
  c.probes.confirm = {"grasp"};
  PlacementSensitiveGraspWorld world;
  const ReachNetwork reach = someReach();
  SimpleTrainerState s = makeSimpleTrainerState(c, 6);
  const auto seen = seenLocations();
  std::optional<TrialRecord> waiting;  // an explored grasp awaiting its confirmation
  std::string confirmedAt;             // where the last confirmed grasp was
  auto seenIndexOf = [&](const std::string& name) {
    return static_cast<std::size_t>(indexOfSeen(seen, name));
  };
  bool followUpDue = false;
  int confirmed = 0, refused = 0, followUps = 0, otherLogged = 0;
  for (int i = 0; i < 600; ++i) {
    const std::size_t before = s.store.size();
    const int trialBefore = s.trial;
    const TrialRecord r = runSimpleTrial(c, s, reach, world, seen);
    const bool grasped = r.outcome == "grasp" && r.score >= r.threshold;
    if (waiting) {
      // the next trial is the confirmation: same place, Δ and request, no noise, no clock
      ASSERT_TRUE(r.probe) << "trial " << i;
      EXPECT_EQ(r.location, waiting->location);
      EXPECT_NE(r.x, waiting->x);  // a fresh placement draw
      EXPECT_EQ(r.perturbation, waiting->perturbation);
      EXPECT_EQ(r.request, "grasp");
      EXPECT_EQ(r.noise, 0.0);
      EXPECT_EQ(s.trial, trialBefore);
      if (grasped) {
        ++confirmed;
        ASSERT_EQ(s.store.size(), before + 2);  // the explored item, then the confirming one
        const ReplayItem& first = s.store.at(before);
        const ReplayItem& second = s.store.at(before + 1);
        EXPECT_EQ(first.input, s.network.makeContext(waiting->goal, SimpleProgram::Grasp));
        EXPECT_EQ(first.score, waiting->score);
        EXPECT_EQ(second.input, s.network.makeContext(r.goal, SimpleProgram::Grasp));
        EXPECT_EQ(second.score, r.score);
        for (const ReplayItem* it : {&first, &second})
          for (int j = 0; j < 3; ++j) EXPECT_EQ(it->target[j], r.perturbation[j]);
        EXPECT_TRUE(r.logged);
        // its chain starts here, as an explored item's would: one probe elsewhere
        ASSERT_EQ(s.probes.size(), 1u);
        EXPECT_NE(s.probes.front().location, seenIndexOf(r.location));
        EXPECT_TRUE(s.probes.front().pendingGoal.empty());
        confirmedAt = r.location;
        followUpDue = true;
      } else {
        ++refused;
        // the explored grasp is never logged; another rich class is logged as any probe's
        EXPECT_EQ(s.store.size(), before + (r.logged ? 1u : 0u));
        EXPECT_TRUE(s.probes.empty());
      }
      waiting.reset();
      continue;
    }
    if (followUpDue) {
      ASSERT_TRUE(r.probe);
      EXPECT_NE(r.location, confirmedAt);
      ++followUps;
      followUpDue = false;
      EXPECT_EQ(s.store.size(), before + (r.logged ? 1u : 0u));  // logged at once
      EXPECT_TRUE(s.probes.empty());  // chain 1: nothing follows a follow-up
      continue;
    }
    ASSERT_FALSE(r.probe) << "trial " << i;
    if (grasped) {
      EXPECT_FALSE(r.logged);
      EXPECT_EQ(s.store.size(), before);
      ASSERT_EQ(s.probes.size(), 1u);
      EXPECT_EQ(s.probes.front().location, seenIndexOf(r.location));
      waiting = r;
    } else if (r.logged) {
      ++otherLogged;  // slaps and punches are logged at once
      EXPECT_NE(r.outcome, "grasp");
      EXPECT_EQ(s.store.size(), before + 1);
    }
  }
  EXPECT_GT(confirmed, 5);
  EXPECT_GT(refused, 5);
  EXPECT_EQ(followUps, confirmed);
  EXPECT_GT(otherLogged, 20);
}
