#include "learning/cascade.h"

#include <stdexcept>
#include <string>

#include "learning/random_draws.h"

namespace causact::learning {

Cascade::Cascade(const CascadeParams& params, std::mt19937_64& rng)
    : contextSize_(params.contextSize) {
  if (params.components.empty()) throw std::invalid_argument("Cascade: no components");
  if (params.contextSize < 1) throw std::invalid_argument("Cascade: empty context");
  for (const auto& c : params.components) codes_.emplace_back(c);
  for (int k = 0; k < getComponentCount(); ++k)
    nets_.emplace_back(MlpShape{getInputSize(k), params.hidden, codes_[k].getSize(),
                                OutputActivation::Sigmoid},
                       rng, params.initRange);
}

Cascade::Cascade(int contextSize, std::vector<CoarseCode> codes, std::vector<Mlp> networks)
    : contextSize_(contextSize), codes_(std::move(codes)), nets_(std::move(networks)) {
  if (codes_.empty() || codes_.size() != nets_.size())
    throw std::invalid_argument("Cascade: need one network per component");
  for (int k = 0; k < getComponentCount(); ++k) {
    const MlpShape s = nets_[k].getShape();
    if (s.inputs != getInputSize(k) || s.outputs != codes_[k].getSize() ||
        s.output != OutputActivation::Sigmoid)
      throw std::invalid_argument("Cascade: network " + std::to_string(k + 1) +
                                  " does not fit the context and codes");
  }
}

int Cascade::getInputSize(int k) const {
  int n = contextSize_;
  for (int j = 0; j < k; ++j) n += codes_[j].getSize();
  return n;
}

CascadeSelection Cascade::calcSelection(const Eigen::VectorXd& context) const {
  return select(context, 0.0, nullptr);
}

CascadeSelection Cascade::calcSelection(const Eigen::VectorXd& context, double noise,
                                        std::mt19937_64& rng) const {
  return select(context, noise, &rng);
}

CascadeSelection Cascade::select(const Eigen::VectorXd& context, double noise,
                                 std::mt19937_64* rng) const {
  if (context.size() != contextSize_)
    throw std::invalid_argument("Cascade: context has " + std::to_string(context.size()) +
                                " values, expected " + std::to_string(contextSize_));
  CascadeSelection s;
  Eigen::VectorXd input = context;
  for (int k = 0; k < getComponentCount(); ++k) {
    const CoarseCode& code = codes_[k];
    Eigen::VectorXd out = nets_[k].calcOutput(input);
    double v = code.decode(out);
    Eigen::VectorXd fed;
    if (rng && noise > 0) {
      const double lo = code.getParams().lo, hi = code.getParams().hi;
      const double half = noise * (hi - lo);
      v = reflectIntoRange(v + drawUniform(*rng, -half, half), lo, hi);
      fed = code.encode(v);
    } else {
      fed = code.encodeWinner(out);
    }
    Eigen::VectorXd next(input.size() + fed.size());
    next << input, fed;
    input = std::move(next);
    s.values.push_back(v);
    s.outputs.push_back(std::move(out));
    s.fed.push_back(std::move(fed));
  }
  return s;
}

double Cascade::train(const Eigen::VectorXd& context, const std::vector<double>& targets,
                      double learningRate, double score, double fedJitter,
                      std::mt19937_64* rng) {
  if (fedJitter > 0.0 && !rng)
    throw std::invalid_argument("Cascade::train: fedJitter needs an rng");
  if (static_cast<int>(targets.size()) != getComponentCount())
    throw std::invalid_argument("Cascade::train: expected " +
                                std::to_string(getComponentCount()) + " targets");
  if (context.size() != contextSize_)
    throw std::invalid_argument("Cascade::train: context size mismatch");
  // input of the last network: [context, code(t_1), …, code(t_{C−1})]; N_k reads its head
  Eigen::VectorXd input(getInputSize(getComponentCount() - 1));
  input.head(contextSize_) = context;
  double e = 0;
  for (int k = 0; k < getComponentCount(); ++k) {
    const int n = getInputSize(k);
    const int m = codes_[k].getSize();
    const Eigen::VectorXd target = codes_[k].encode(targets[k]);
    e += nets_[k].train(input.head(n), target, learningRate, score);  // teacher forcing
    if (k + 1 == getComponentCount()) break;
    input.segment(n, m) = target;  // fed on to N_{k+1}, …
    if (fedJitter > 0.0 && drawUniform01(*rng) < fedJitter) {
      const double side = drawUniform01(*rng) < 0.5 ? -1.0 : 1.0;
      input.segment(n, m) = codes_[k].encode(targets[k] + side * codes_[k].getBucketWidth());
    }
  }
  return e;
}

bool Cascade::operator==(const Cascade& o) const {
  return contextSize_ == o.contextSize_ && codes_ == o.codes_ && nets_ == o.nets_;
}

}  // namespace causact::learning
