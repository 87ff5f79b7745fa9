// The t-test against a hand-computed textbook example.
#include "studies/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace causact {
namespace {

// Two samples of five: a = 1..5 (mean 3, SS 10), b = 3..7 (mean 5, SS 10).
// Pooled variance = 20 / 8 = 2.5; se = sqrt(2.5 · (1/5 + 1/5)) = 1;
// t = (3 − 5) / 1 = −2 with 8 degrees of freedom. Student t tables give the
// two-sided p for |t| = 2, ν = 8 as 0.0805 (one-sided 0.0403).
TEST(Statistics, UnpairedTTestMatchesTheHandComputedExample) {
  const TTestResult r = calcUnpairedTTest({1, 2, 3, 4, 5}, {3, 4, 5, 6, 7});
  EXPECT_DOUBLE_EQ(r.t, -2.0);
  EXPECT_DOUBLE_EQ(r.dof, 8.0);
  EXPECT_NEAR(r.pTwoSided, 0.0805, 5e-4);
  EXPECT_NEAR(r.pOneSided, 1.0 - 0.0403, 5e-4);  // P(T ≥ −2)
  const TTestResult s = calcUnpairedTTest({3, 4, 5, 6, 7}, {1, 2, 3, 4, 5});
  EXPECT_NEAR(s.pOneSided, 0.0403, 5e-4);
}

TEST(Statistics, DegenerateSamples) {
  EXPECT_EQ(calcUnpairedTTest({1, 1}, {1, 1}).pTwoSided, 1.0);
  EXPECT_EQ(calcUnpairedTTest({1, 1}, {0, 0}).pOneSided, 0.0);
  EXPECT_THROW(calcUnpairedTTest({}, {1}), std::invalid_argument);
}

}  // namespace
// numpy.percentile([7, 1, 3, 9, 5, 11], [25, 50, 75]) = 3.5, 6, 8.5; one value is all three.
TEST(Statistics, QuartilesInterpolateBetweenOrderStatistics) {
  const Quartiles q = calcQuartiles({7, 1, 3, 9, 5, 11});
  EXPECT_DOUBLE_EQ(q.q1, 3.5);
  EXPECT_DOUBLE_EQ(q.median, 6.0);
  EXPECT_DOUBLE_EQ(q.q3, 8.5);
  EXPECT_EQ(q.n, 6);
  const Quartiles one = calcQuartiles({2.5});
  EXPECT_DOUBLE_EQ(one.q1, 2.5);
  EXPECT_DOUBLE_EQ(one.q3, 2.5);
  EXPECT_THROW(calcQuartiles({}), std::invalid_argument);
}

// scipy.stats.ttest_rel([0.9, 0.8, 1.0, 0.7, 0.95], [0.8, 0.75, 0.8, 0.72, 0.85]):
// t = 2.388889, p (two-sided) = 0.075259; the 95 % interval of [2, 4, 6]: 4 ± 4.3027·2/√3.
TEST(Statistics, PairedTTestAndMeanInterval) {
  const TTestResult r = calcPairedTTest({0.9, 0.8, 1.0, 0.7, 0.95}, {0.8, 0.75, 0.8, 0.72, 0.85});
  EXPECT_NEAR(r.t, 2.388889, 1e-5);
  EXPECT_NEAR(r.pTwoSided, 0.075259, 1e-5);
  EXPECT_NEAR(r.pOneSided, 0.075259 / 2, 1e-5);
  EXPECT_EQ(r.dof, 4);
  const MeanInterval m = calcMeanInterval({2, 4, 6});
  EXPECT_DOUBLE_EQ(m.mean, 4);
  EXPECT_DOUBLE_EQ(m.sd, 2);
  EXPECT_NEAR(m.high - m.mean, 4.302653 * 2 / std::sqrt(3.0), 1e-5);
  EXPECT_THROW(calcPairedTTest({1}, {1, 2}), std::invalid_argument);
}

}  // namespace causact
