#include "learning/coarse_code.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace causact::learning {

CoarseCode::CoarseCode(const CoarseCodeParams& params) : p_(params) {
  if (!(p_.hi > p_.lo)) throw std::invalid_argument("CoarseCode: need hi > lo");
  if (p_.buckets < 3) throw std::invalid_argument("CoarseCode: need at least 3 buckets");
  if (!(p_.flank >= 0 && p_.flank < p_.peak))
    throw std::invalid_argument("CoarseCode: need 0 <= flank < peak");
}

int CoarseCode::calcBucket(double v) const {
  const double u = (v - p_.lo) / getBucketWidth();
  if (!(u > 0)) return 0;  // also NaN
  return std::min(p_.buckets - 1, static_cast<int>(u));
}

Eigen::VectorXd CoarseCode::encode(double v) const {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(p_.buckets);
  const int i = calcBucket(v);
  a[i] = p_.peak;
  if (i > 0) a[i - 1] = p_.flank;
  if (i + 1 < p_.buckets) a[i + 1] = p_.flank;
  return a;
}

int CoarseCode::calcWinner(const Eigen::VectorXd& a) const {
  if (a.size() != p_.buckets)
    throw std::invalid_argument("CoarseCode: expected " + std::to_string(p_.buckets) +
                                " activations, got " + std::to_string(a.size()));
  int best = 0;
  for (int i = 1; i < p_.buckets; ++i)
    if (a[i] > a[best]) best = i;
  return best;
}

double CoarseCode::decode(const Eigen::VectorXd& a) const {
  const int i = calcWinner(a);
  const double w = getBucketWidth();
  const double aw = std::max(0.0, a[i]);
  const double imputed = p_.flank / p_.peak * aw;
  const double left = i > 0 ? std::max(0.0, a[i - 1]) : imputed;
  const double right = i + 1 < p_.buckets ? std::max(0.0, a[i + 1]) : imputed;
  const double sum = left + aw + right;
  if (!(sum > 0)) return getMidpoint(i);
  // Σ a_j m_j / Σ a_j with m_{i±1} = m_i ± w
  const double v = getMidpoint(i) + w * (right - left) / sum;
  return std::clamp(v, p_.lo, p_.hi);
}

Eigen::VectorXd CoarseCode::encodeWinner(const Eigen::VectorXd& a) const {
  return encode(getMidpoint(calcWinner(a)));
}

bool CoarseCode::operator==(const CoarseCode& o) const {
  return p_.lo == o.p_.lo && p_.hi == o.p_.hi && p_.buckets == o.p_.buckets &&
         p_.peak == o.p_.peak && p_.flank == o.p_.flank;
}

}  // namespace causact::learning
