// Algorithm 3 on an analytic fake world: events become reliable, the plan is learned, and the
// planned action feeds the causative network before any event.
#include "learning/causative_trainer.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "fake_worlds.h"

using namespace causact::learning;
using causact::learning::testing::checkJitteredPlacement;
using causact::learning::testing::FakeWorld;
using causact::learning::testing::seenLocations;

namespace {

CausativeConfig testConfig() {
  CausativeConfig c;
  c.trials = 1200;
  for (auto* r : {&c.delta1, &c.delta2}) r->lo = {-0.6, -0.6, -0.6}, r->hi = {0.6, 0.6, 0.6};
  c.replay.noise.initial = 1.0;
  c.replay.noise.annealSteps = 900;
  c.replay.threshold = {0.0, 0.2, 900};
  c.replay.learningRate = 0.3;
  c.replay.epochsPerRetrain = 1;
  return c;
}

ReachNetwork someReach() {
  std::mt19937_64 rng(5);
  return makeReachNetwork(ReachConfig{}, rng);
}

}  // namespace

TEST(CausativeTrainer, FakeWorldEventRateImprovesAndPlansAreLearned) {
  const CausativeConfig c = testConfig();
  FakeWorld world;
  const ReachNetwork reach = someReach();
  CausativeTrainerState s = makeCausativeTrainerState(c, 3);
  const auto curve = trainCausative(c, s, reach, world, seenLocations(), c.trials);
  const double first = calcSuccessRate(curve, 0, 200), last = calcSuccessRate(curve, 1000, 1200);
  const double eval = evaluateCausative(reach, s.network, s.plan, c.objects, world, seenLocations());
  EXPECT_GT(last, first + 0.4) << "first " << first << " last " << last;
  EXPECT_GE(eval, 0.9);
  for (const auto& o : c.objects) {
    const ActionPlan p = s.plan.calcPlan(o.name);
    EXPECT_EQ(p.steps[0], PlanUnit::Cause) << o.name;
    EXPECT_EQ(p.steps[1], toPlanUnit(o.affords)) << o.name;
  }
  for (const auto& r : curve) {
    EXPECT_EQ(r.enabled, "causative");  // "cause" enables the causative network
    EXPECT_EQ(r.perturbation.size(), 6u);
  }
}

TEST(CausativeTrainer, PlannedActionReachesTheNetworkBeforeAnyEvent) {
  CausativeConfig c = testConfig();
  c.replay.noise.initial = 0.0;  // so the applied (Δ1, Δ2) is the network's own output
  FakeWorld world;
  const ReachNetwork reach = someReach();
  CausativeTrainerState s = makeCausativeTrainerState(c, 11);
  const CausativeTrainerState before = s;
  const TrialRecord r = runCausativeTrial(c, s, reach, world, seenLocations());
  ASSERT_EQ(world.causativeCalls, 1);  // the first causative action: no event seen before it
  const CausativeAction planned = before.plan.calcPlan(r.request).getPlannedAction();
  EXPECT_EQ(r.planningInput, CausativeActionNetwork::makePlanningInput(planned));
  const PerturbationPair d = before.network.calcPerturbations(r.goal, planned);
  const std::vector<double> expect{d.delta1[0], d.delta1[1], d.delta1[2],
                                   d.delta2[0], d.delta2[1], d.delta2[2]};
  EXPECT_EQ(r.perturbation, expect);
  // and the planning input matters: some other planned action gives another sequence
  bool differs = false;
  for (CausativeAction a : {CausativeAction::Squash, CausativeAction::Bend, CausativeAction::Open})
    if (a != planned) {
      const PerturbationPair o = before.network.calcPerturbations(r.goal, a);
      differs = differs || o.delta1 != d.delta1 || o.delta2 != d.delta2;
    }
  EXPECT_TRUE(differs);
}

TEST(CausativeTrainer, EvaluationWithoutCausePlanFails) {
  const CausativeConfig c = testConfig();
  FakeWorld world;
  const ReachNetwork reach = someReach();
  CausativeTrainerState s = makeCausativeTrainerState(c, 5);
  // teach the plan network a plan that does not start with "cause"
  const Eigen::VectorXd x = s.plan.makeInput("lever");
  Eigen::VectorXd t = Eigen::VectorXd::Zero(8);
  t[1] = 1, t[4 + 1] = 1;  // [bend, bend]
  Mlp net = s.plan.getNetwork();
  for (int i = 0; i < 500; ++i) net.train(x, t, 0.5);
  const PlanActivationNetwork plan(s.plan.getCategories(), net);
  const TrialRecord r = runCausativeEvaluationTrial(reach, s.network, plan, c.objects[0], world,
                                                    seenLocations()[0]);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.outcome, "no-cause-plan");
  EXPECT_EQ(world.causativeCalls, 0);
}

TEST(CausativeTrainer, SameSeedSameCurve) {
  const CausativeConfig c = testConfig();
  FakeWorld w1, w2;
  const ReachNetwork reach = someReach();
  CausativeTrainerState a = makeCausativeTrainerState(c, 8), b = makeCausativeTrainerState(c, 8);
  EXPECT_EQ(trainCausative(c, a, reach, w1, seenLocations(), 200),
            trainCausative(c, b, reach, w2, seenLocations(), 200));
  EXPECT_EQ(a, b);
}

TEST(CausativeTrainer, BatchesGiveTheSameRecordsOnOneWorldOrTwo) {
  CausativeConfig c = testConfig();
  c.replay.trialsPerUpdate = 2;
  FakeWorld a1, b1, b2;
  const ReachNetwork reach = someReach();
  CausativeTrainerState one = makeCausativeTrainerState(c, 8), two = makeCausativeTrainerState(c, 8);
  EXPECT_EQ(
      trainCausative(c, one, reach, std::vector<StageWorld*>{&a1}, seenLocations(), 120),
      trainCausative(c, two, reach, std::vector<StageWorld*>{&b1, &b2}, seenLocations(), 120));
  EXPECT_EQ(one, two);
  EXPECT_GT(b2.causativeCalls, 0);
}

TEST(CausativeTrainer, BatchDoneSeesEachBatchAndLeavesTheRecordsAlone) {
  CausativeConfig c = testConfig();
  c.replay.trialsPerUpdate = 3;
  c.probes.chain = 2;
  FakeWorld w1, w2;
  const ReachNetwork reach = someReach();
  CausativeTrainerState a = makeCausativeTrainerState(c, 8), b = makeCausativeTrainerState(c, 8);
  std::vector<std::vector<TrialRecord>> seen;
  const auto observed = trainCausative(
      c, a, reach, std::vector<StageWorld*>{&w1}, seenLocations(), 100,
      [&](const std::vector<TrialRecord>& soFar) { seen.push_back(soFar); });
  EXPECT_EQ(observed, trainCausative(c, b, reach, w2, seenLocations(), 100));
  EXPECT_EQ(a, b);
  ASSERT_FALSE(seen.empty());
  EXPECT_GT(a.probeTrials, 0);
  EXPECT_EQ(seen.back(), observed);
  // one call per batch: every batch but the last is full, and each report extends the last
  for (std::size_t k = 0; k < seen.size(); ++k) {
    if (k + 1 < seen.size()) {
      EXPECT_EQ(seen[k].size(), 3 * (k + 1));
    }
    EXPECT_TRUE(std::equal(seen[k].begin(), seen[k].end(), observed.begin()));
  }
}

TEST(CausativeTrainer, PlacementsAreSeenLocationsJitteredByAtMostPlacementJitter) {
  CausativeConfig c = testConfig();
  c.placementJitter = 0.01;
  FakeWorld world;
  const ReachNetwork reach = someReach();
  CausativeTrainerState s = makeCausativeTrainerState(c, 6);
  const auto seen = seenLocations();
  double largest = 0.0;
  for (int i = 0; i < 200; ++i) {
    const CausativeTrialPlan plan = planCausativeTrial(c, s, reach, world, seen);
    largest = std::max(largest, checkJitteredPlacement(plan.at, plan.record, seen, c.placementJitter));
  }
  EXPECT_GT(largest, 0.9 * c.placementJitter);
}

TEST(CausativeTrainer, ProbesTryTheLoggedPerturbationsOnTheSameObjectElsewhere) {
  CausativeConfig c = testConfig();
  c.probes.chain = 1;
  FakeWorld world;
  const ReachNetwork reach = someReach();
  CausativeTrainerState s = makeCausativeTrainerState(c, 3);
  std::optional<TrialRecord> logged;
  int probes = 0;
  for (int i = 0; i < 500; ++i) {
    const int trialBefore = s.trial;
    const TrialRecord r = runCausativeTrial(c, s, reach, world, seenLocations());
    EXPECT_EQ(r.trial, i);
    if (r.probe) {
      ++probes;
      ASSERT_TRUE(logged.has_value()) << "trial " << i;
      EXPECT_FALSE(logged->probe);  // chain 1: a probe never follows a probe
      EXPECT_EQ(r.request, logged->request);  // the same object
      EXPECT_NE(r.location, logged->location);
      EXPECT_EQ(r.perturbation, logged->perturbation);  // Δ1 and Δ2
      EXPECT_EQ(r.noise, 0.0);
      EXPECT_EQ(s.trial, trialBefore);
    } else {
      EXPECT_EQ(s.trial, trialBefore + 1);
    }
    if (r.logged) {  // explored or probe: its group is (seen location it ran at, event)
      const ReplayItem& it = s.store.at(s.store.size() - 1);
      const Eigen::Index n = it.input.size();  // the last 3 context units: the event's unit
      int event = 0;
      for (int k = 1; k < 3; ++k)
        if (it.input[n - 3 + k] > it.input[n - 3 + event]) event = k;
      const auto seen = seenLocations();
      const auto at = std::find_if(seen.begin(), seen.end(),
                                   [&](const Location& l) { return l.name == r.location; });
      ASSERT_NE(at, seen.end());
      EXPECT_EQ(it.group, static_cast<int>(at - seen.begin()) * 3 + event) << "trial " << i;
    }
    logged = r.logged ? std::optional<TrialRecord>(r) : std::nullopt;
  }
  EXPECT_EQ(s.probeTrials, probes);
  EXPECT_GT(probes, 10);
}
