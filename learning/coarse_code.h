// Coarse (place) coding of an angle over 10 buckets (paper §2.3.2).
#pragma once

#include <Eigen/Dense>

namespace causact::learning {

/// Range and activation levels of a coarse code.
struct CoarseCodeParams {
  double lo = -1.0;     ///< lower end of the coded range [rad, or the value's unit]
  double hi = 1.0;      ///< upper end of the coded range [same unit]
  int buckets = 10;     ///< neurons; bucket i is [lo + i·w, lo + (i+1)·w), w = (hi − lo)/buckets
  double peak = 1.0;    ///< activation of the neuron whose bucket holds the value
  double flank = 0.5;   ///< activation of its two neighbours (one at an end of the range)
};

/// The coarse code of paper §2.3.2.
///
/// Each neuron stands for the mid-point of its bucket. encode(v): the neuron of
/// v's bucket at `peak`, its flanks at `flank`, the rest 0 (values outside the
/// range are clamped to it). decode(a): the most active neuron (the lowest
/// index on a tie) and its flanks; the activity-weighted average of their
/// mid-points. At an end of the range the missing flank is imputed as a unit
/// one bucket beyond the range with activity (flank/peak)·a_winner — the level an
/// encoded value at the winner's mid-point would give it — so that
/// decode(encode(v)) is the mid-point of v's bucket everywhere (|error| ≤ w/2),
/// while an asymmetric existing flank still shifts the value. The decoded value
/// is clamped to [lo, hi]. Graded flanks were not taken
/// (choice measured: docs/experiments.md, "graded coarse-code flanks").
class CoarseCode {
 public:
  CoarseCode() = default;
  /// @throws std::invalid_argument if hi ≤ lo, buckets < 3 or not 0 ≤ flank < peak.
  explicit CoarseCode(const CoarseCodeParams& params);

  const CoarseCodeParams& getParams() const { return p_; }
  int getSize() const { return p_.buckets; }
  /// Bucket width w [unit of the value].
  double getBucketWidth() const { return (p_.hi - p_.lo) / p_.buckets; }
  /// Mid-point of bucket i.
  double getMidpoint(int i) const { return p_.lo + (i + 0.5) * getBucketWidth(); }
  /// Bucket holding v (clamped to the range).
  int calcBucket(double v) const;

  /// Coarse code of v (buckets).
  Eigen::VectorXd encode(double v) const;
  /// Value represented by activations `a` (buckets). @throws std::invalid_argument on size.
  double decode(const Eigen::VectorXd& a) const;
  /// Index of the most active neuron (lowest on a tie).
  int calcWinner(const Eigen::VectorXd& a) const;
  /// What feeds the next network (paper §2.3.2): the code of the winner's mid-point, i.e.
  /// every other unit zeroed and the winner and its flanks at the code's levels (peak,
  /// flank), not at their raw activations (why: cascade.h).
  Eigen::VectorXd encodeWinner(const Eigen::VectorXd& a) const;

  bool operator==(const CoarseCode& o) const;

 private:
  CoarseCodeParams p_;
};

}  // namespace causact::learning
