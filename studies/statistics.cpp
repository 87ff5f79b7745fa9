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

TTestResult calcPairedTTest(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || a.size() != b.size())
    throw std::invalid_argument("paired t-test: samples empty or of different lengths");
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  const double n = static_cast<double>(d.size());
  const double m = std::accumulate(d.begin(), d.end(), 0.0) / n;
  double ss = 0;
  for (double x : d) ss += (x - m) * (x - m);
  TTestResult r;
  r.dof = n - 1;
  if (r.dof < 1) return r;
  const double se = std::sqrt(ss / r.dof / n);
  if (se == 0) {
    if (m == 0) return r;
    r.t = m > 0 ? INFINITY : -INFINITY;
    r.pOneSided = m > 0 ? 0.0 : 1.0;
    r.pTwoSided = 0.0;
    return r;
  }
  r.t = m / se;
  const boost::math::students_t dist(r.dof);
  r.pOneSided = boost::math::cdf(boost::math::complement(dist, r.t));
  r.pTwoSided = 2 * boost::math::cdf(boost::math::complement(dist, std::abs(r.t)));
  return r;
}

MeanInterval calcMeanInterval(const std::vector<double>& v) {
  if (v.empty()) throw std::invalid_argument("mean interval: no values");
  MeanInterval r;
  r.n = static_cast<int>(v.size());
  r.mean = std::accumulate(v.begin(), v.end(), 0.0) / r.n;
  r.low = r.high = r.mean;
  if (r.n < 2) return r;
  double ss = 0;
  for (double x : v) ss += (x - r.mean) * (x - r.mean);
  r.sd = std::sqrt(ss / (r.n - 1));
  const boost::math::students_t dist(r.n - 1);
  const double half = boost::math::quantile(dist, 0.975) * r.sd / std::sqrt(double(r.n));
  r.low = r.mean - half;
  r.high = r.mean + half;
  return r;
}

}  // namespace causact
