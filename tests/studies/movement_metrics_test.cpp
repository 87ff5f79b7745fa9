// Movement metrics against paths whose values are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "studies/movement_metrics.h"

namespace causact {
namespace {

using Path = std::vector<std::array<double, 3>>;

/// Samples x(s), s = t/T in [0, 1], every `dt`.
template <class F>
void sample(double T, double dt, F x, std::vector<double>& t, Path& p) {
  const int n = static_cast<int>(std::lround(T / dt));
  for (int k = 0; k <= n; ++k) {
    t.push_back(k * dt);
    p.push_back(x(k * dt / T));
  }
}

double minimumJerk(double s) { return 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5); }

// A straight minimum-jerk reach of amplitude A in time T: ratio 1, no deviation, one speed peak
// of 1.875 A/T, and dimensionless jerk T³/v²·∫|x⃛|² = 720/1.875² (∫x⃛² = 720 A²/T⁵).
TEST(MovementMetrics, MinimumJerkReach) {
  std::vector<double> t;
  Path p;
  const double A = 0.3, T = 0.8;
  sample(T, 0.001, [&](double s) { return std::array<double, 3>{0.1 + A * minimumJerk(s), 0.2, 0.1}; }, t, p);
  const MovementMetrics m = calcMovementMetrics(t, p);
  EXPECT_NEAR(m.pathLength, A, 1e-9);
  EXPECT_NEAR(m.pathRatio, 1.0, 1e-9);
  EXPECT_NEAR(m.maxDeviation, 0.0, 1e-12);
  EXPECT_NEAR(m.peakSpeed, 1.875 * A / T, 1e-4);
  EXPECT_EQ(m.speedPeaks, 1);
  EXPECT_NEAR(m.logDimensionlessJerk, -std::log(720 / (1.875 * 1.875)), 2e-2);
}

// A half circle of radius r at constant speed: length π r over a chord 2r, deviation r.
TEST(MovementMetrics, HalfCircle) {
  std::vector<double> t;
  Path p;
  const double r = 0.1;
  sample(1.0, 0.001, [&](double s) {
    return std::array<double, 3>{r * std::cos(M_PI * (1 - s)), r * std::sin(M_PI * s), 0.0};
  }, t, p);
  const MovementMetrics m = calcMovementMetrics(t, p);
  EXPECT_NEAR(m.pathRatio, M_PI / 2, 1e-5);
  EXPECT_NEAR(m.maxDeviation, r, 1e-6);
}

// Two minimum-jerk submovements one after the other: two speed peaks; a wiggle of 3 % of the peak speed does
// not count as a peak of its own.
TEST(MovementMetrics, CountsProminentSpeedPeaks) {
  std::vector<double> t;
  Path p;
  sample(1.0, 0.001, [&](double s) {
    const double x = s < 0.5 ? 0.1 * minimumJerk(2 * s) : 0.1 + 0.1 * minimumJerk(2 * s - 1);
    return std::array<double, 3>{x, 0.0, 0.0};
  }, t, p);
  EXPECT_EQ(calcMovementMetrics(t, p).speedPeaks, 2);
  std::vector<double> t2;
  Path p2;
  sample(1.0, 0.001, [&](double s) {
    return std::array<double, 3>{0.2 * minimumJerk(s) + 0.0001 * std::sin(40 * M_PI * s), 0.0, 0.0};
  }, t2, p2);
  EXPECT_EQ(calcMovementMetrics(t2, p2).speedPeaks, 1);
  // a movement that ends at its top speed (the first half of a minimum-jerk reach) has one
  std::vector<double> t3;
  Path p3;
  sample(0.5, 0.001, [&](double s) { return std::array<double, 3>{0.2 * minimumJerk(0.5 * s), 0.0, 0.0}; },
         t3, p3);
  EXPECT_EQ(calcMovementMetrics(t3, p3).speedPeaks, 1);
}

}  // namespace
}  // namespace causact
