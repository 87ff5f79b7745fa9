// The N1 → N2 → … cascade that selects the components of a perturbation one by one
// (paper §2.3.2, Figure 5; unrolled to two perturbations for Algorithm 3).
#pragma once

#include <random>
#include <vector>

#include <Eigen/Dense>

#include "learning/coarse_code.h"
#include "learning/mlp.h"

namespace causact::learning {

/// Sizes of a cascade.
struct CascadeParams {
  int contextSize = 1;                        ///< context units (e.g. goal state + program code)
  std::vector<CoarseCodeParams> components;   ///< one coarse code per selected component, in order
  int hidden = 15;                            ///< logistic hidden units per network (paper: 15)
  double initRange = 0.5;                     ///< initial weights uniform in ±initRange
};

/// What a cascade selected, and the layers it passed on.
struct CascadeSelection {
  std::vector<double> values;              ///< selected component values (components)
  std::vector<Eigen::VectorXd> outputs;    ///< raw coarse-coded output of N_k (buckets each)
  std::vector<Eigen::VectorXd> fed;        ///< layer N_k passed on to N_{k+1}.. (buckets each)
};

/// Networks N1..NC; N_k maps [context, fed_1, …, fed_{k−1}] to a coarse-coded
/// component (paper §2.3.2).
///
/// Running: N_k's output is decoded (winner + flanks), and the winner's code (all
/// other units zeroed, the winner and its flanks at the code's levels) is appended to
/// the next network's input, so each network selects one of the alternatives the
/// earlier selections allow; the raw winner-kept activations are not fed on, since the
/// next network was trained on codes
/// (choice measured: docs/experiments.md, "cascade feeds codes, not raw activations").
/// Exploring adds uniform noise of half-width a·(hi − lo) to each selected value
/// (reflected into the range) and feeds the code of the value actually chosen,
/// so later components condition on what will be applied. Training on an item
/// uses the target components' codes as the earlier networks' outputs (teacher
/// forcing) and the target's code as N_k's target.
class Cascade {
 public:
  Cascade() = default;
  /// Fresh networks from `rng`. @throws std::invalid_argument on empty components.
  Cascade(const CascadeParams& params, std::mt19937_64& rng);
  /// From saved parts. @throws std::invalid_argument if the networks do not fit the codes.
  Cascade(int contextSize, std::vector<CoarseCode> codes, std::vector<Mlp> networks);

  int getContextSize() const { return contextSize_; }
  int getComponentCount() const { return static_cast<int>(codes_.size()); }
  const CoarseCode& getCode(int k) const { return codes_.at(k); }
  const Mlp& getNetwork(int k) const { return nets_.at(k); }
  /// Input size of N_k: contextSize + Σ_{j<k} buckets_j.
  int getInputSize(int k) const;

  /// Noise-free selection (evaluation). @throws std::invalid_argument on context size.
  CascadeSelection calcSelection(const Eigen::VectorXd& context) const;
  /// Exploration: noise half-width `noise` as a fraction of each component's range.
  CascadeSelection calcSelection(const Eigen::VectorXd& context, double noise,
                                 std::mt19937_64& rng) const;
  /// One SGD step of every N_k on (context → targets) with rate learningRate × score;
  /// returns the summed squared error before the step. With fedJitter > 0 (needs `rng`),
  /// each target's code fed on to the later networks is, with that probability, the code
  /// of the value one bucket width to either side (equally likely; the later networks'
  /// targets stay the item's), so a later network keeps its item's choice when an earlier
  /// network's winner lands one bucket off, as it may between the contexts it was trained
  /// at. The shifted value is clamped into the range like any encoded value, so a target
  /// in an edge bucket is shifted (inward) only half the times it is drawn. N_k's own
  /// target is never shifted; with fedJitter 0 nothing is drawn from `rng`.
  double train(const Eigen::VectorXd& context, const std::vector<double>& targets,
               double learningRate, double score = 1.0, double fedJitter = 0.0,
               std::mt19937_64* rng = nullptr);

  bool operator==(const Cascade& o) const;

 private:
  CascadeSelection select(const Eigen::VectorXd& context, double noise,
                          std::mt19937_64* rng) const;

  int contextSize_ = 0;
  std::vector<CoarseCode> codes_;
  std::vector<Mlp> nets_;
};

}  // namespace causact::learning
