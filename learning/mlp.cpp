#include "learning/mlp.h"

#include <stdexcept>
#include <string>

#include "learning/random_draws.h"

namespace causact::learning {
namespace {

Eigen::VectorXd logistic(const Eigen::VectorXd& a) {
  return (1.0 + (-a.array()).exp()).inverse().matrix();
}

}  // namespace

Eigen::VectorXd MlpGradient::flat() const {
  Eigen::VectorXd p(w1.size() + b1.size() + w2.size() + b2.size());
  p << Eigen::Map<const Eigen::VectorXd>(w1.data(), w1.size()), b1,
      Eigen::Map<const Eigen::VectorXd>(w2.data(), w2.size()), b2;
  return p;
}

Mlp::Mlp(const MlpShape& s, std::mt19937_64& rng, double initRange) : output_(s.output) {
  if (s.inputs < 1 || s.hidden < 1 || s.outputs < 1)
    throw std::invalid_argument("Mlp: every layer needs at least one unit");
  w1_.resize(s.hidden, s.inputs);
  b1_.resize(s.hidden);
  w2_.resize(s.outputs, s.hidden);
  b2_.resize(s.outputs);
  // a fixed draw order (W1 column-major, b1, W2, b2) keeps seeds reproducible
  for (Eigen::Index i = 0; i < w1_.size(); ++i) w1_.data()[i] = drawUniform(rng, -initRange, initRange);
  for (Eigen::Index i = 0; i < b1_.size(); ++i) b1_[i] = drawUniform(rng, -initRange, initRange);
  for (Eigen::Index i = 0; i < w2_.size(); ++i) w2_.data()[i] = drawUniform(rng, -initRange, initRange);
  for (Eigen::Index i = 0; i < b2_.size(); ++i) b2_[i] = drawUniform(rng, -initRange, initRange);
}

Mlp::Mlp(OutputActivation output, Eigen::MatrixXd w1, Eigen::VectorXd b1, Eigen::MatrixXd w2,
         Eigen::VectorXd b2)
    : output_(output), w1_(std::move(w1)), b1_(std::move(b1)), w2_(std::move(w2)),
      b2_(std::move(b2)) {
  if (w1_.rows() < 1 || w1_.cols() < 1 || b1_.size() != w1_.rows() || w2_.cols() != w1_.rows() ||
      w2_.rows() < 1 || b2_.size() != w2_.rows())
    throw std::invalid_argument("Mlp: inconsistent layer sizes");
}

MlpShape Mlp::getShape() const {
  return {static_cast<int>(w1_.cols()), static_cast<int>(w1_.rows()),
          static_cast<int>(w2_.rows()), output_};
}

int Mlp::getParameterCount() const {
  return static_cast<int>(w1_.size() + b1_.size() + w2_.size() + b2_.size());
}

Eigen::VectorXd Mlp::getParameters() const { return MlpGradient{w1_, b1_, w2_, b2_}.flat(); }

void Mlp::setParameters(const Eigen::VectorXd& p) {
  if (p.size() != getParameterCount())
    throw std::invalid_argument("Mlp::setParameters: expected " +
                                std::to_string(getParameterCount()) + " values, got " +
                                std::to_string(p.size()));
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < w1_.size(); ++i) w1_.data()[i] = p[k++];
  for (Eigen::Index i = 0; i < b1_.size(); ++i) b1_[i] = p[k++];
  for (Eigen::Index i = 0; i < w2_.size(); ++i) w2_.data()[i] = p[k++];
  for (Eigen::Index i = 0; i < b2_.size(); ++i) b2_[i] = p[k++];
}

Eigen::VectorXd Mlp::calcHidden(Mlp::Input x) const {
  if (x.size() != w1_.cols())
    throw std::invalid_argument("Mlp: input has " + std::to_string(x.size()) +
                                " values, the network takes " + std::to_string(w1_.cols()));
  return logistic(w1_ * x + b1_);
}

Eigen::VectorXd Mlp::calcOutput(Input x) const {
  const Eigen::VectorXd a = w2_ * calcHidden(x) + b2_;
  return output_ == OutputActivation::Sigmoid ? logistic(a) : a;
}

double Mlp::calcError(Input x, Input target) const {
  return 0.5 * (calcOutput(x) - target).squaredNorm();
}

MlpGradient Mlp::calcGradient(Input x, Input target) const {
  if (target.size() != w2_.rows())
    throw std::invalid_argument("Mlp: target has " + std::to_string(target.size()) +
                                " values, the network gives " + std::to_string(w2_.rows()));
  const Eigen::VectorXd h = calcHidden(x);
  const Eigen::VectorXd a = w2_ * h + b2_;
  Eigen::VectorXd y = output_ == OutputActivation::Sigmoid ? logistic(a) : a;
  // δ2 = ∂E/∂a2, δ1 = ∂E/∂a1 (backpropagation)
  Eigen::VectorXd d2 = y - target;
  if (output_ == OutputActivation::Sigmoid) d2 = d2.cwiseProduct(y.cwiseProduct((1.0 - y.array()).matrix()));
  const Eigen::VectorXd d1 =
      (w2_.transpose() * d2).cwiseProduct(h.cwiseProduct((1.0 - h.array()).matrix()));
  return {d1 * x.transpose(), d1, d2 * h.transpose(), d2};
}

void Mlp::applyStep(const MlpGradient& g, double rate) {
  w1_ -= rate * g.w1;
  b1_ -= rate * g.b1;
  w2_ -= rate * g.w2;
  b2_ -= rate * g.b2;
}

double Mlp::train(Input x, Input target, double learningRate,
                  double score) {
  if (target.size() != w2_.rows())
    throw std::invalid_argument("Mlp: target has " + std::to_string(target.size()) +
                                " values, the network gives " + std::to_string(w2_.rows()));
  // one forward pass, then the backpropagated step applied in place (same maths as
  // applyStep(calcGradient(x, t), rate), without the temporaries)
  const Eigen::VectorXd h = calcHidden(x);
  Eigen::VectorXd y = w2_ * h + b2_;
  if (output_ == OutputActivation::Sigmoid) y = logistic(y);
  Eigen::VectorXd d2 = y - target;
  const double e = 0.5 * d2.squaredNorm();
  const double rate = learningRate * score;
  if (!(rate > 0)) return e;
  if (output_ == OutputActivation::Sigmoid) d2.array() *= y.array() * (1.0 - y.array());
  Eigen::VectorXd d1 = w2_.transpose() * d2;
  d1.array() *= h.array() * (1.0 - h.array());
  w2_.noalias() -= (rate * d2) * h.transpose();
  b2_.noalias() -= rate * d2;
  w1_.noalias() -= (rate * d1) * x.transpose();
  b1_.noalias() -= rate * d1;
  return e;
}

bool Mlp::operator==(const Mlp& o) const {
  return output_ == o.output_ && w1_.rows() == o.w1_.rows() && w1_.cols() == o.w1_.cols() &&
         w2_.rows() == o.w2_.rows() && w1_ == o.w1_ && b1_ == o.b1_ && w2_ == o.w2_ &&
         b2_ == o.b2_;
}

}  // namespace causact::learning
