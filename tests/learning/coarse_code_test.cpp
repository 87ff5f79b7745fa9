// Coarse code of paper §2.3.2: round trips, flanks at the ends, winner kept.
#include "learning/coarse_code.h"

#include <gtest/gtest.h>

using namespace causact::learning;

TEST(CoarseCode, EncodeHasPeakAndTwoFlanks) {
  const CoarseCode c({-1.0, 1.0});
  const Eigen::VectorXd a = c.encode(0.05);  // bucket 5 = [0, 0.2)
  EXPECT_EQ(a.size(), 10);
  for (int i = 0; i < 10; ++i)
    EXPECT_DOUBLE_EQ(a[i], i == 5 ? 1.0 : (i == 4 || i == 6) ? 0.5 : 0.0);
}

TEST(CoarseCode, EndsHaveOneFlank) {
  const CoarseCode c({0.0, 1.0});
  const Eigen::VectorXd lo = c.encode(0.0), hi = c.encode(1.0);
  EXPECT_DOUBLE_EQ(lo[0], 1.0);
  EXPECT_DOUBLE_EQ(lo[1], 0.5);
  EXPECT_DOUBLE_EQ(lo.sum(), 1.5);
  EXPECT_DOUBLE_EQ(hi[9], 1.0);
  EXPECT_DOUBLE_EQ(hi[8], 0.5);
  EXPECT_DOUBLE_EQ(hi.sum(), 1.5);
  EXPECT_DOUBLE_EQ(c.encode(-5.0)[0], 1.0);  // clamped
}

TEST(CoarseCode, RoundTripWithinHalfABucketOverTheRange) {
  for (const CoarseCodeParams& p :
       {CoarseCodeParams{-0.8, 0.8}, CoarseCodeParams{0.0, 2.5}, CoarseCodeParams{-1, 1, 7, 0.9, 0.3}}) {
    const CoarseCode c(p);
    const double half = 0.5 * c.getBucketWidth();
    for (int k = 0; k <= 1000; ++k) {
      const double v = p.lo + (p.hi - p.lo) * k / 1000.0;
      EXPECT_LE(std::abs(c.decode(c.encode(v)) - v), half + 1e-12) << v;
    }
  }
}

TEST(CoarseCode, DecodeIsWeightedAverageOfWinnerAndFlanks) {
  const CoarseCode c({0.0, 1.0});
  Eigen::VectorXd a = Eigen::VectorXd::Zero(10);
  a[3] = 0.9, a[4] = 0.6, a[2] = 0.3, a[8] = 0.8;  // unit 8 is not a flank: ignored
  const double expect = (0.3 * 0.25 + 0.9 * 0.35 + 0.6 * 0.45) / (0.3 + 0.9 + 0.6);
  EXPECT_NEAR(c.decode(a), expect, 1e-12);
}

TEST(CoarseCode, EncodeWinnerIsTheWinnersCodeWithTheRestZeroed) {
  const CoarseCode c({0.0, 1.0});
  Eigen::VectorXd a(10);
  a << 0.1, 0.2, 0.3, 0.9, 0.6, 0.2, 0.1, 0.4, 0.8, 0.05;
  const Eigen::VectorXd k = c.encodeWinner(a);
  for (int i = 0; i < 10; ++i) EXPECT_DOUBLE_EQ(k[i], i == 3 ? 1.0 : (i == 2 || i == 4) ? 0.5 : 0.0);
  EXPECT_EQ(c.calcWinner(k), c.calcWinner(a));
  // at the end of the range the one flank is kept; the far unit 0 is zeroed
  Eigen::VectorXd end = Eigen::VectorXd::Zero(10);
  end[9] = 1, end[8] = 0.4, end[0] = 0.7;
  const Eigen::VectorXd ke = c.encodeWinner(end);
  EXPECT_DOUBLE_EQ(ke[0], 0.0);
  EXPECT_DOUBLE_EQ(ke[9], 1.0);
  EXPECT_DOUBLE_EQ(ke[8], 0.5);
  EXPECT_DOUBLE_EQ(ke.sum(), 1.5);
  // a tie goes to the lower unit, also when its decoded value lies on the bucket's edge
  Eigen::VectorXd tie = Eigen::VectorXd::Zero(10);
  tie[4] = 0.8, tie[5] = 0.8;
  EXPECT_EQ(c.encodeWinner(tie), c.encode(c.getMidpoint(4)));
}

TEST(CoarseCode, RejectsBadParameters) {
  EXPECT_THROW(CoarseCode({1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(CoarseCode({0.0, 1.0, 2}), std::invalid_argument);
  EXPECT_THROW(CoarseCode({0.0, 1.0, 10, 0.5, 0.6}), std::invalid_argument);
  EXPECT_THROW(CoarseCode({0.0, 1.0}).decode(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}
