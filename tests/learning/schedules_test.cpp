// Exploration noise anneals to zero; the logging threshold rises.
#include "learning/schedules.h"

#include <gtest/gtest.h>

using namespace causact::learning;

TEST(NoiseSchedule, AnnealsMonotonicallyToZero) {
  for (AnnealShape shape : {AnnealShape::Linear, AnnealShape::Exponential}) {
    NoiseSchedule s;
    s.initial = 0.8;
    s.annealSteps = 100;
    s.shape = shape;
    EXPECT_DOUBLE_EQ(s.calcAmplitude(0), 0.8);
    double prev = s.calcAmplitude(0);
    for (int t = 1; t <= 150; ++t) {
      const double a = s.calcAmplitude(t);
      EXPECT_LE(a, prev);
      EXPECT_GE(a, 0.0);
      prev = a;
    }
    EXPECT_EQ(s.calcAmplitude(100), 0.0);
    EXPECT_EQ(s.calcAmplitude(1000), 0.0);
    EXPECT_GT(s.calcAmplitude(99), 0.0);
  }
  NoiseSchedule e;
  e.shape = AnnealShape::Exponential;
  NoiseSchedule l;
  EXPECT_LT(e.calcAmplitude(e.annealSteps / 2), l.calcAmplitude(l.annealSteps / 2));
}

TEST(ThresholdSchedule, RisesToItsFinalValue) {
  ThresholdSchedule s{0.1, 0.5, 200};
  EXPECT_DOUBLE_EQ(s.calcThreshold(0), 0.1);
  EXPECT_DOUBLE_EQ(s.calcThreshold(100), 0.3);
  EXPECT_DOUBLE_EQ(s.calcThreshold(200), 0.5);
  EXPECT_DOUBLE_EQ(s.calcThreshold(5000), 0.5);
  for (int t = 1; t < 300; ++t) EXPECT_GE(s.calcThreshold(t), s.calcThreshold(t - 1));
}
