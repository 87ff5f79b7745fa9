// Backpropagation against central finite differences; score-weighted steps.
#include "learning/mlp.h"

#include <gtest/gtest.h>

#include "learning/random_draws.h"

using namespace causact::learning;

namespace {

Eigen::VectorXd randomVector(int n, std::mt19937_64& rng, double lo, double hi) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = drawUniform(rng, lo, hi);
  return v;
}

void checkGradient(OutputActivation act, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const int in = 2 + static_cast<int>(drawIndex(rng, 5));
  const int hid = 1 + static_cast<int>(drawIndex(rng, 8));
  const int out = 1 + static_cast<int>(drawIndex(rng, 6));
  Mlp net({in, hid, out, act}, rng, 1.5);
  const Eigen::VectorXd x = randomVector(in, rng, -2, 2);
  const Eigen::VectorXd t = randomVector(out, rng, 0, 1);
  const Eigen::VectorXd g = net.calcGradient(x, t).flat();
  const Eigen::VectorXd p0 = net.getParameters();
  ASSERT_EQ(g.size(), p0.size());
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < p0.size(); ++i) {
    Eigen::VectorXd p = p0;
    p[i] += h;
    net.setParameters(p);
    const double ep = net.calcError(x, t);
    p[i] = p0[i] - h;
    net.setParameters(p);
    const double em = net.calcError(x, t);
    const double fd = (ep - em) / (2 * h);
    EXPECT_NEAR(g[i], fd, 1e-7 + 1e-5 * std::abs(fd)) << "parameter " << i << " seed " << seed;
  }
  net.setParameters(p0);
}

}  // namespace

TEST(Mlp, GradientMatchesFiniteDifferencesSigmoid) {
  for (std::uint64_t s = 1; s <= 5; ++s) checkGradient(OutputActivation::Sigmoid, s);
}

TEST(Mlp, GradientMatchesFiniteDifferencesLinear) {
  for (std::uint64_t s = 11; s <= 15; ++s) checkGradient(OutputActivation::Linear, s);
}

TEST(Mlp, SameSeedSameWeights) {
  std::mt19937_64 a(7), b(7), c(8);
  EXPECT_EQ(Mlp({3, 3, 3}, a), Mlp({3, 3, 3}, b));
  std::mt19937_64 a2(7);
  EXPECT_NE(Mlp({3, 3, 3}, a2), Mlp({3, 3, 3}, c));
}

TEST(Mlp, ScoreScalesTheLearningRate) {
  std::mt19937_64 rng(3);
  const Mlp start({4, 5, 2}, rng);
  const Eigen::VectorXd x = Eigen::Vector4d(0.3, -0.2, 0.9, 0.1), t = Eigen::Vector2d(0.8, 0.1);
  Mlp zero = start, one = start, two = start;
  zero.train(x, t, 0.7, 0.0);
  EXPECT_EQ(zero, start);  // score 0 changes nothing
  one.train(x, t, 0.7, 1.0);
  two.train(x, t, 0.7, 2.0);
  const Eigen::VectorXd d1 = one.getParameters() - start.getParameters();
  const Eigen::VectorXd d2 = two.getParameters() - start.getParameters();
  EXPECT_GT(d1.norm(), 0);
  EXPECT_LT((d2 - 2 * d1).norm(), 1e-12 * d1.norm());  // doubling the score doubles the step
}

TEST(Mlp, TrainingReducesError) {
  std::mt19937_64 rng(5);
  Mlp net({2, 6, 1, OutputActivation::Sigmoid}, rng);
  const Eigen::VectorXd x = Eigen::Vector2d(0.5, -0.5), t = Eigen::VectorXd::Constant(1, 0.9);
  const double e0 = net.calcError(x, t);
  for (int i = 0; i < 200; ++i) net.train(x, t, 0.5);
  EXPECT_LT(net.calcError(x, t), 0.1 * e0);
}

TEST(Mlp, RejectsWrongSizes) {
  std::mt19937_64 rng(1);
  Mlp net({3, 2, 2}, rng);
  EXPECT_THROW(net.calcOutput(Eigen::VectorXd::Zero(2)), std::invalid_argument);
  EXPECT_THROW(net.calcGradient(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
  EXPECT_THROW(net.setParameters(Eigen::VectorXd::Zero(1)), std::invalid_argument);
}
