// The store of logged items (paper Appendix: the most recent 200; or balanced over groups) and
// score-weighted replay.
#include "learning/replay_store.h"

#include <gtest/gtest.h>

#include "learning/replay_training.h"

using namespace causact::learning;

namespace {
ReplayItem item(double v, double score = 1.0) {
  return {Eigen::VectorXd::Constant(1, v), Eigen::VectorXd::Constant(1, 0.5), score};
}
}  // namespace

TEST(ReplayStore, DefaultCapacityIs200) { EXPECT_EQ(ReplayStore().capacity(), 200u); }

TEST(ReplayStore, KeepsTheMostRecentInInsertionOrder) {
  ReplayStore s(5);
  for (int i = 0; i < 3; ++i) s.add(item(i));
  ASSERT_EQ(s.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(s.at(i).input[0], i);
  for (int i = 3; i < 12; ++i) s.add(item(i));
  ASSERT_EQ(s.size(), 5u);  // oldest dropped first
  int expect = 7;
  for (const ReplayItem& it : s) EXPECT_EQ(it.input[0], expect++);
  EXPECT_THROW(ReplayStore(0), std::invalid_argument);
}

TEST(ReplayStore, InPlaceOfAlikeDropsTheOldestItemOfTheSameClass) {
  // input = (value, class one-hot ×2); tail 2 = the class
  auto classed = [](double v, int cls) {
    Eigen::VectorXd in(3);
    in << v, cls == 0 ? 1.0 : 0.0, cls == 1 ? 1.0 : 0.0;
    return ReplayItem{in, Eigen::VectorXd::Constant(1, 0.5), 1.0};
  };
  ReplayStore s(4);
  s.add(classed(0, 0));
  s.addInPlaceOfAlike(classed(1, 1), 2);  // not full: appended
  s.add(classed(2, 1));
  s.add(classed(3, 0));
  s.addInPlaceOfAlike(classed(4, 1), 2);  // full: drops item 1, the oldest of class 1
  std::vector<double> order;
  for (const ReplayItem& it : s) order.push_back(it.input[0]);
  EXPECT_EQ(order, (std::vector<double>{0, 2, 3, 4}));
  s.addInPlaceOfAlike(classed(5, 0), 2);  // drops item 0
  s.addInPlaceOfAlike(classed(6, 0), 2);  // drops item 3
  order.clear();
  for (const ReplayItem& it : s) order.push_back(it.input[0]);
  EXPECT_EQ(order, (std::vector<double>{2, 4, 5, 6}));
  ReplayStore one(2);  // no item of its class: the oldest goes, as with add
  one.add(classed(0, 0));
  one.add(classed(1, 0));
  one.addInPlaceOfAlike(classed(2, 1), 2);
  EXPECT_EQ(one.at(0).input[0], 1);
  EXPECT_EQ(one.at(1).input[0], 2);
}

TEST(ReplayStore, BalancedDropsTheOldestItemOfTheLargestGroup) {
  auto grouped = [](double v, int group) {
    ReplayItem it = item(v);
    it.group = group;
    return it;
  };
  ReplayStore s(4, true);
  EXPECT_TRUE(s.isBalanced());
  EXPECT_FALSE(ReplayStore(4).isBalanced());
  s.add(grouped(0, 7));  // group 7: the rare one
  s.add(grouped(1, 1));
  s.add(grouped(2, 1));
  s.add(grouped(3, 1));
  auto values = [&] {
    std::vector<double> v;
    for (const ReplayItem& it : s) v.push_back(it.input[0]);
    return v;
  };
  s.add(grouped(4, 1));  // full: group 1 (3 items) loses its oldest, item 1; item 0 stays
  EXPECT_EQ(values(), (std::vector<double>{0, 2, 3, 4}));
  s.add(grouped(5, 7));  // group 1 is still the largest
  EXPECT_EQ(values(), (std::vector<double>{0, 3, 4, 5}));
  s.add(grouped(6, 7));  // groups of 2 and 2: the oldest item's group (7) loses item 0
  EXPECT_EQ(values(), (std::vector<double>{3, 4, 5, 6}));
  // a tie between groups 1 = {10, 12} and 7 = {11, 13}: group 1's item is the oldest, group 7
  // the higher id and the newest item; only "the oldest item's group" drops item 10
  ReplayStore tie(4, true);
  tie.add(grouped(10, 1));
  tie.add(grouped(11, 7));
  tie.add(grouped(12, 1));
  tie.add(grouped(13, 7));
  tie.add(grouped(14, 3));
  std::vector<double> kept;
  for (const ReplayItem& it : tie) kept.push_back(it.input[0]);
  EXPECT_EQ(kept, (std::vector<double>{11, 12, 13, 14}));
  // in place of alike, a balanced store adds as add() does: the oldest item of the largest
  // group goes (20), not the item alike (21, which a plain store would drop)
  ReplayStore inPlace(2, true);
  inPlace.add(grouped(20, 5));
  inPlace.add(grouped(21, 5));
  inPlace.addInPlaceOfAlike(grouped(21, 6), 1);
  EXPECT_EQ(inPlace.at(0).input[0], 21);
  EXPECT_EQ(inPlace.at(0).group, 5);
  EXPECT_EQ(inPlace.at(1).group, 6);
  // with one group it is the FIFO
  ReplayStore one(3, true), fifo(3);
  for (int i = 0; i < 9; ++i) {
    one.add(item(i));
    fifo.add(item(i));
  }
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(one.at(i), fifo.at(i));
}

TEST(ReplayStore, EpochOrderIsAPermutation) {
  std::mt19937_64 rng(1);
  auto order = drawEpochOrder(50, rng);
  std::sort(order.begin(), order.end());
  for (std::size_t i = 0; i < 50; ++i) EXPECT_EQ(order[i], i);
}

TEST(ReplayStore, ScoreWeightsTheLearningRate) {
  std::mt19937_64 init(9);
  const Mlp start({1, 4, 1}, init);
  // an item with score 0 changes nothing
  ReplayStore zero;
  zero.add(item(0.3, 0.0));
  Mlp a = start;
  std::mt19937_64 rng(1);
  retrainOnStore(a, zero, 0.5, 3, rng);
  EXPECT_EQ(a, start);
  // doubling the score doubles the first step
  ReplayStore one, two;
  one.add(item(0.3, 0.4));
  two.add(item(0.3, 0.8));
  Mlp b = start, c = start;
  std::mt19937_64 r1(1), r2(1);
  retrainOnStore(b, one, 0.5, 1, r1);
  retrainOnStore(c, two, 0.5, 1, r2);
  const Eigen::VectorXd d1 = b.getParameters() - start.getParameters();
  const Eigen::VectorXd d2 = c.getParameters() - start.getParameters();
  EXPECT_GT(d1.norm(), 0);
  EXPECT_LT((d2 - 2 * d1).norm(), 1e-12 * d1.norm());
  // a coverage weight (ReplayItem::weight) multiplies the score: score 0.8 at weight 0.5
  // takes score 0.4's step
  ReplayStore weighed;
  ReplayItem half = item(0.3, 0.8);
  half.weight = 0.5;
  weighed.add(half);
  Mlp w = start;
  std::mt19937_64 r3(1);
  retrainOnStore(w, weighed, 0.5, 1, r3);
  EXPECT_LT((w.getParameters() - b.getParameters()).norm(), 1e-15);
}
