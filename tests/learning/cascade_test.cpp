// The cascade picks one of two valid answers consistently; a per-component regressor averages.
#include "learning/cascade.h"

#include <gtest/gtest.h>

#include "learning/random_draws.h"

using namespace causact::learning;

namespace {

// two valid answers for input x ∈ [−1, 1]: (a, f(a)) or (b, f(b)) with f(v) = 1 − v
std::array<double, 2> answerA(double x) { return {0.2 + 0.1 * x, 0.8 - 0.1 * x}; }
std::array<double, 2> answerB(double x) { return {0.8 - 0.1 * x, 0.2 + 0.1 * x}; }

bool isValid(double x, double c0, double c1, double tol) {
  const auto a = answerA(x), b = answerB(x);
  return (std::abs(c0 - a[0]) < tol && std::abs(c1 - a[1]) < tol) ||
         (std::abs(c0 - b[0]) < tol && std::abs(c1 - b[1]) < tol);
}

}  // namespace

TEST(Cascade, SizesFollowFigure5) {
  std::mt19937_64 rng(1);
  CascadeParams p;
  p.contextSize = 6;
  p.components = {{-0.8, 0.8}, {-0.8, 0.8}, {-0.8, 0.8}};
  const Cascade c(p, rng);
  EXPECT_EQ(c.getComponentCount(), 3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(c.getNetwork(k).getShape().hidden, 15);
    EXPECT_EQ(c.getNetwork(k).getShape().outputs, 10);
    EXPECT_EQ(c.getNetwork(k).getShape().inputs, 6 + 10 * k);
  }
  const CascadeSelection s = c.calcSelection(Eigen::VectorXd::Zero(6));
  ASSERT_EQ(s.values.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    // the winner's code, as the next network was trained on (teacher forcing), not raw levels
    EXPECT_EQ(s.fed[k], c.getCode(k).encodeWinner(s.outputs[k]));
    EXPECT_DOUBLE_EQ(s.values[k], c.getCode(k).decode(s.outputs[k]));
  }
}

TEST(Cascade, ExplorationNoiseStaysInRange) {
  std::mt19937_64 rng(2);
  CascadeParams p;
  p.contextSize = 1;
  p.components = {{-0.5, 0.5}, {0.0, 1.0}};
  const Cascade c(p, rng);
  for (int i = 0; i < 500; ++i) {
    const auto s = c.calcSelection(Eigen::VectorXd::Constant(1, 0.3), 1.0, rng);
    EXPECT_GE(s.values[0], -0.5);
    EXPECT_LE(s.values[0], 0.5);
    EXPECT_GE(s.values[1], 0.0);
    EXPECT_LE(s.values[1], 1.0);
    EXPECT_EQ(s.fed[0], c.getCode(0).encode(s.values[0]));  // what is applied is fed on
  }
}

TEST(Cascade, PicksOneOfTwoValidAnswersWhereARegressorAverages) {
  std::mt19937_64 rng(42);
  // training data: each item takes answer A or B at random
  std::vector<std::pair<double, std::array<double, 2>>> items;
  for (int i = 0; i < 200; ++i) {
    const double x = drawUniform(rng, -1, 1);
    items.push_back({x, drawUniform01(rng) < 0.5 ? answerA(x) : answerB(x)});
  }
  CascadeParams p;
  p.contextSize = 1;
  p.components = {{0.0, 1.0}, {0.0, 1.0}};
  Cascade cascade(p, rng);
  Mlp regressor({1, 15, 2, OutputActivation::Linear}, rng);
  for (int epoch = 0; epoch < 150; ++epoch)
    for (const auto& [x, t] : items) {
      const Eigen::VectorXd xv = Eigen::VectorXd::Constant(1, x);
      cascade.train(xv, {t[0], t[1]}, 0.5);
      regressor.train(xv, Eigen::Vector2d(t[0], t[1]), 0.05);
    }
  int cascadeValid = 0, regressorValid = 0, n = 0;
  const double tol = 0.1;  // one bucket
  for (int k = 0; k <= 40; ++k, ++n) {
    const double x = -1.0 + k / 20.0;
    const Eigen::VectorXd xv = Eigen::VectorXd::Constant(1, x);
    const auto s = cascade.calcSelection(xv);
    cascadeValid += isValid(x, s.values[0], s.values[1], tol) ? 1 : 0;
    const Eigen::VectorXd r = regressor.calcOutput(xv);
    regressorValid += isValid(x, r[0], r[1], tol) ? 1 : 0;
    // the regressor's components sit between the two answers: the average
    EXPECT_NEAR(r[0], 0.5, 0.15);
  }
  EXPECT_GE(cascadeValid, n * 9 / 10) << "cascade valid " << cascadeValid << "/" << n;
  EXPECT_LE(regressorValid, n / 10) << "regressor valid " << regressorValid << "/" << n;
}

TEST(Cascade, FedJitterKeepsTheLaterChoiceWhenTheEarlierIsOneBucketOff) {
  // two nearby contexts, one item each, 10 buckets of 0.1 over [0, 1]:
  // A at x = 0 → (0.75, 0.65) and B at x = 0.2 → (0.65, 0.15); A's first component one
  // bucket off is B's
  std::mt19937_64 rng(7);
  CascadeParams p;
  p.contextSize = 1;
  p.components = {{0.0, 1.0}, {0.0, 1.0}};
  const Eigen::VectorXd A = Eigen::VectorXd::Constant(1, 0.0);
  const Eigen::VectorXd B = Eigen::VectorXd::Constant(1, 0.2);
  const CoarseCode code0({0.0, 1.0}), code1({0.0, 1.0});
  auto secondGiven = [&](const Cascade& c, const Eigen::VectorXd& context, double fed) {
    Eigen::VectorXd in(1 + code0.getSize());
    in << context, code0.encode(fed);
    return code1.decode(c.getNetwork(1).calcOutput(in));
  };
  auto trained = [&](double fedJitter) {
    std::mt19937_64 r(3);
    Cascade c(p, r);
    for (int step = 0; step < 6000; ++step) {
      if (step % 2 == 0) c.train(A, {0.75, 0.65}, 0.5, 1.0, fedJitter, &rng);
      else c.train(B, {0.65, 0.15}, 0.5, 1.0, fedJitter, &rng);
    }
    return c;
  };
  const Cascade plain = trained(0.0);
  EXPECT_EQ(rng, std::mt19937_64(7));  // fed jitter 0 draws nothing
  const Cascade jittered = trained(0.5);
  EXPECT_NE(rng, std::mt19937_64(7));
  // N1 is trained on its own targets, never shifted: the same network bit for bit
  EXPECT_EQ(plain.getNetwork(0), jittered.getNetwork(0));
  for (const Cascade* c : {&plain, &jittered}) {  // both learn the items themselves
    EXPECT_NEAR(secondGiven(*c, A, 0.75), 0.65, 0.05);
    EXPECT_NEAR(secondGiven(*c, B, 0.65), 0.15, 0.05);
    EXPECT_NEAR(c->calcSelection(A).values[0], 0.75, 0.05);
    EXPECT_NEAR(c->calcSelection(B).values[0], 0.65, 0.05);
  }
  // A with its first component one bucket off, onto B's: teacher forcing alone gives B's
  // second component, fed jitter keeps A's
  EXPECT_NEAR(secondGiven(jittered, A, 0.65), 0.65, 0.05);
  EXPECT_NEAR(secondGiven(plain, A, 0.65), 0.15, 0.05);
  EXPECT_NEAR(secondGiven(jittered, B, 0.75), 0.15, 0.05);  // and B's, one bucket the other way
  EXPECT_NEAR(secondGiven(plain, B, 0.75), 0.65, 0.05);
  Cascade c = plain;
  EXPECT_THROW(c.train(A, {0.75, 0.65}, 0.5, 1.0, 0.5, nullptr), std::invalid_argument);
}

TEST(Cascade, RejectsInconsistentParts) {
  std::mt19937_64 rng(3);
  Mlp wrong({5, 15, 10}, rng);
  EXPECT_THROW(Cascade(4, {CoarseCode({0, 1})}, {wrong}), std::invalid_argument);
  CascadeParams p;
  p.contextSize = 2;
  EXPECT_THROW(Cascade(p, rng), std::invalid_argument);
}
