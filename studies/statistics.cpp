#include "studies/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <boost/math/distributions/students_t.hpp>

namespace causact {

TTestResult calcUnpairedTTest(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("t-test: empty sample");
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / na;
  const double mb = std::accumulate(b.begin(), b.end(), 0.0) / nb;
  double ssa = 0, ssb = 0;
  for (double x : a) ssa += (x - ma) * (x - ma);
  for (double x : b) ssb += (x - mb) * (x - mb);
  TTestResult r;
  r.dof = na + nb - 2;
  if (r.dof < 1) return r;
  const double pooled = (ssa + ssb) / r.dof;
  const double se = std::sqrt(pooled * (1 / na + 1 / nb));
  if (se == 0) {
    if (ma == mb) return r;
    r.t = ma > mb ? INFINITY : -INFINITY;
    r.pOneSided = ma > mb ? 0.0 : 1.0;
    r.pTwoSided = 0.0;
    return r;
  }
  r.t = (ma - mb) / se;
  const boost::math::students_t dist(r.dof);
  r.pOneSided = boost::math::cdf(boost::math::complement(dist, r.t));
  r.pTwoSided = 2 * boost::math::cdf(boost::math::complement(dist, std::abs(r.t)));
  return r;
}

Quartiles calcQuartiles(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("quartiles: no values");
  std::sort(values.begin(), values.end());
  auto at = [&](double p) {
    const double h = (values.size() - 1) * p;
    const std::size_t lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (h - lo) * (values[hi] - values[lo]);
  };
  return {at(0.25), at(0.5), at(0.75), static_cast<int>(values.size())};
}

}  // namespace causact
