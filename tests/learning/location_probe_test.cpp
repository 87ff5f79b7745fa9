// Cross-location probes: where a trial starts, and which probe follows a logged item.
#include "learning/location_probe.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

using namespace causact::learning;

TEST(LocationProbe, AnExploredItemLeadsToAProbeAtAnUntriedLocation) {
  std::mt19937_64 rng(1);
  std::map<std::size_t, int> drawn;
  for (int i = 0; i < 3000; ++i) {
    const auto p = makeFollowUpProbe(std::nullopt, 2, 4, 2, 1, {0.1, -0.2, 0.3}, rng);
    ASSERT_TRUE(p.has_value());
    EXPECT_NE(p->location, 2u);
    EXPECT_EQ(p->tried, (std::vector<bool>{p->location == 0, p->location == 1, true,
                                          p->location == 3}));
    EXPECT_EQ(p->chainLeft, 1);
    EXPECT_EQ(p->request, 1);
    EXPECT_EQ(p->perturbation, (std::vector<double>{0.1, -0.2, 0.3}));
    ++drawn[p->location];
  }
  // uniform over the three untried locations: 1000 each, σ ≈ 26
  ASSERT_EQ(drawn.size(), 3u);
  for (const auto& [loc, n] : drawn) EXPECT_NEAR(n, 1000, 120) << "location " << loc;
}

TEST(LocationProbe, ChainsEndWhenSpentOrWhenEveryLocationWasTried) {
  std::mt19937_64 rng(2);
  EXPECT_FALSE(makeFollowUpProbe(std::nullopt, 0, 4, 0, 0, {0, 0, 0}, rng));  // chain 0: off
  auto first = makeFollowUpProbe(std::nullopt, 0, 3, 5, 0, {0, 0, 0}, rng);
  ASSERT_TRUE(first);
  auto second = makeFollowUpProbe(first, first->location, 3, 5, 2, {0, 0, 0}, rng);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->tried, (std::vector<bool>{true, true, true}));
  EXPECT_EQ(second->request, 2);  // the class the probe itself produced
  EXPECT_FALSE(makeFollowUpProbe(second, second->location, 3, 5, 0, {0, 0, 0}, rng));
  auto once = makeFollowUpProbe(std::nullopt, 0, 5, 1, 0, {0, 0, 0}, rng);
  ASSERT_TRUE(once);
  EXPECT_EQ(once->chainLeft, 0);
  EXPECT_FALSE(makeFollowUpProbe(once, once->location, 5, 1, 0, {0, 0, 0}, rng));
  EXPECT_THROW(makeFollowUpProbe(std::nullopt, 5, 5, 1, 0, {0, 0, 0}, rng),
               std::invalid_argument);
}

TEST(LocationProbe, ASweepVisitsEveryOtherLocationOnceWhateverHappensAndThenEnds) {
  std::mt19937_64 rng(4);
  for (int run = 0; run < 50; ++run) {
    auto p = makeSweepProbe(std::nullopt, 3, 5, 0, {0.4, -0.1, 0.2}, 1, rng);
    std::vector<std::size_t> visited;
    int recurred = 1;
    while (p) {
      EXPECT_TRUE(p->sweep);
      EXPECT_EQ(p->request, 0);  // the swept class, not what a probe produced
      EXPECT_EQ(p->perturbation, (std::vector<double>{0.4, -0.1, 0.2}));
      EXPECT_EQ(p->recurred, recurred);
      EXPECT_EQ(p->chainLeft, 0);  // it does not chain
      EXPECT_TRUE(p->tried[p->location]);
      visited.push_back(p->location);
      recurred += run % 2;  // a hit in odd runs, a miss in even ones: the sweep goes on
      p = makeSweepProbe(p, p->location, 5, 0, p->perturbation, recurred, rng);
    }
    std::sort(visited.begin(), visited.end());
    EXPECT_EQ(visited, (std::vector<std::size_t>{0, 1, 2, 4})) << "run " << run;
  }
  EXPECT_FALSE(makeSweepProbe(std::nullopt, 0, 1, 0, {0, 0, 0}, 1, rng));  // one location
  EXPECT_THROW(makeSweepProbe(std::nullopt, 5, 5, 0, {0, 0, 0}, 1, rng), std::invalid_argument);
}

TEST(LocationProbe, ATrialStartsAtTheFirstWaitingProbeOrADrawnLocation) {
  std::mt19937_64 rng(3);
  std::deque<LocationProbe> probes;
  const TrialStart drawnStart = startTrial(probes, 6, rng);
  EXPECT_FALSE(drawnStart.probe);
  EXPECT_LT(drawnStart.seenIndex, 6u);
  LocationProbe a, b;
  a.location = 4;
  b.location = 1;
  a.tried = b.tried = std::vector<bool>(6, false);
  probes = {a, b};
  const std::mt19937_64 before = rng;
  const TrialStart probed = startTrial(probes, 6, rng);
  ASSERT_TRUE(probed.probe);
  EXPECT_EQ(probed.seenIndex, 4u);
  EXPECT_EQ(probes.size(), 1u);
  EXPECT_EQ(rng, before);  // a probe draws nothing
  probes.front().location = 6;
  EXPECT_THROW(startTrial(probes, 6, rng), std::invalid_argument);
  probes.front().location = 1;
  probes.front().tried.resize(7);  // made for another set of seen locations
  EXPECT_THROW(startTrial(probes, 6, rng), std::invalid_argument);
  EXPECT_EQ(probes.size(), 1u);  // a refused probe stays where it was
}
