// A fully connected network with one hidden layer, trained by backpropagation
// (paper §2.3.1–2.3.2: Rumelhart et al. 1986; Appendix: score-weighted learning rate).
#pragma once

#include <random>

#include <Eigen/Dense>

namespace causact::learning {

/// Activation of the output layer; the hidden layer is always logistic.
enum class OutputActivation { Sigmoid, Linear };

/// Layer sizes of an Mlp.
struct MlpShape {
  int inputs = 1;   ///< input units
  int hidden = 1;   ///< logistic hidden units
  int outputs = 1;  ///< output units
  OutputActivation output = OutputActivation::Sigmoid;
};

/// Gradient of the squared error E = ½‖y − t‖² for one item, in the Mlp's layout.
struct MlpGradient {
  Eigen::MatrixXd w1;  ///< ∂E/∂W1 (hidden × inputs)
  Eigen::VectorXd b1;  ///< ∂E/∂b1 (hidden)
  Eigen::MatrixXd w2;  ///< ∂E/∂W2 (outputs × hidden)
  Eigen::VectorXd b2;  ///< ∂E/∂b2 (outputs)
  /// All entries as one vector, in the order of Mlp::getParameters().
  Eigen::VectorXd flat() const;
};

/// y = f(W2·σ(W1·x + b1) + b2) with σ logistic and f logistic or identity.
///
/// Training is plain stochastic gradient descent on ½‖y − t‖² per item; the
/// step for an item is learningRate × score (paper Appendix: "the learning rate
/// used ... for any given logged training item is a function of a score";
/// we take the simplest such function, proportionality).
class Mlp {
 public:
  /// A vector argument; binds to VectorXd and to segments of one without a copy.
  using Input = const Eigen::Ref<const Eigen::VectorXd>&;

  Mlp() = default;
  /// Weights and biases uniform in [−initRange, initRange], drawn from `rng`.
  Mlp(const MlpShape& shape, std::mt19937_64& rng, double initRange = 0.5);
  /// From explicit parameters. @throws std::invalid_argument on inconsistent sizes.
  Mlp(OutputActivation output, Eigen::MatrixXd w1, Eigen::VectorXd b1, Eigen::MatrixXd w2,
      Eigen::VectorXd b2);

  MlpShape getShape() const;
  const Eigen::MatrixXd& getW1() const { return w1_; }
  const Eigen::VectorXd& getB1() const { return b1_; }
  const Eigen::MatrixXd& getW2() const { return w2_; }
  const Eigen::VectorXd& getB2() const { return b2_; }

  /// Number of weights and biases.
  int getParameterCount() const;
  /// W1 (column-major), b1, W2 (column-major), b2 as one vector.
  Eigen::VectorXd getParameters() const;
  /// Inverse of getParameters(). @throws std::invalid_argument on a size mismatch.
  void setParameters(const Eigen::VectorXd& p);

  /// Output activations for input `x` (inputs). @throws std::invalid_argument on size.
  Eigen::VectorXd calcOutput(Input x) const;
  /// Hidden activations σ(W1·x + b1) (hidden).
  Eigen::VectorXd calcHidden(Input x) const;
  /// ½‖y(x) − t‖².
  double calcError(Input x, Input target) const;
  /// Backpropagated gradient of calcError at (x, t).
  MlpGradient calcGradient(Input x, Input target) const;
  /// Parameters −= rate · g.
  void applyStep(const MlpGradient& g, double rate);
  /// One SGD step on (x, t) with rate learningRate × score; returns the error
  /// before the step. score ≤ 0 leaves the network unchanged.
  double train(Input x, Input target, double learningRate,
               double score = 1.0);

  bool operator==(const Mlp& o) const;
  bool operator!=(const Mlp& o) const { return !(*this == o); }

 private:
  OutputActivation output_ = OutputActivation::Sigmoid;
  Eigen::MatrixXd w1_;
  Eigen::VectorXd b1_;
  Eigen::MatrixXd w2_;
  Eigen::VectorXd b2_;
};

}  // namespace causact::learning
