#include "studies/movement_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace causact {

namespace {

using P3 = std::array<double, 3>;

P3 minus(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double norm(const P3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
double dot(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// Number of maxima of `v` whose prominence is at least `minProminence`.
int countProminentPeaks(const std::vector<double>& v, double minProminence) {
  int peaks = 0;
  const int n = static_cast<int>(v.size());
  for (int i = 0; i < n; ++i) {
    const bool risesLeft = i == 0 || v[i] > v[i - 1];
    const bool fallsRight = i == n - 1 || v[i] >= v[i + 1];
    if (!(risesLeft && fallsRight)) continue;
    // the lowest value on each side before a higher one (or the end); a maximum at an end of
    // the record (a movement that arrives at its top speed) has only the one side
    double left = v[i], right = v[i];
    for (int j = i - 1; j >= 0 && v[j] <= v[i]; --j) left = std::min(left, v[j]);
    for (int j = i + 1; j < n && v[j] <= v[i]; ++j) right = std::min(right, v[j]);
    const double base = i == 0 ? right : i == n - 1 ? left : std::max(left, right);
    if (v[i] - base >= minProminence) ++peaks;
  }
  return peaks;
}

}  // namespace

std::vector<double> calcSpeeds(const std::vector<double>& t, const std::vector<P3>& p) {
  const std::size_t n = p.size();
  std::vector<double> v(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? i : i + 1;
    v[i] = norm(minus(p[b], p[a])) / (t[b] - t[a]);
  }
  return v;
}

MovementMetrics calcMovementMetrics(const std::vector<double>& t, const std::vector<P3>& p) {
  if (t.size() != p.size() || t.size() < 7)
    throw std::invalid_argument("movement metrics: need at least 7 samples, one time each");
  MovementMetrics m;
  const std::size_t n = p.size();
  m.duration = t.back() - t.front();
  for (std::size_t i = 1; i < n; ++i) m.pathLength += norm(minus(p[i], p[i - 1]));
  const P3 line = minus(p.back(), p.front());
  m.straightDistance = norm(line);
  m.pathRatio = m.straightDistance > 0 ? m.pathLength / m.straightDistance : 0.0;
  for (const P3& x : p) {
    const P3 r = minus(x, p.front());
    double s = m.straightDistance > 0 ? dot(r, line) / (m.straightDistance * m.straightDistance) : 0;
    s = std::clamp(s, 0.0, 1.0);
    const P3 d = {r[0] - s * line[0], r[1] - s * line[1], r[2] - s * line[2]};
    m.maxDeviation = std::max(m.maxDeviation, norm(d));
  }
  const std::vector<double> v = calcSpeeds(t, p);
  m.peakSpeed = *std::max_element(v.begin(), v.end());
  m.speedPeaks = countProminentPeaks(v, kPeakProminence * m.peakSpeed);
  // third differences (p[i+2] − 3p[i+1] + 3p[i] − p[i−1]) / h³ at the midpoints, integrated
  // with the midpoint rule
  double jerk2 = 0;
  for (std::size_t i = 1; i + 2 < n; ++i) {
    const double h = (t[i + 2] - t[i - 1]) / 3;
    double sq = 0;
    for (int k = 0; k < 3; ++k) {
      const double j = (p[i + 2][k] - 3 * p[i + 1][k] + 3 * p[i][k] - p[i - 1][k]) / (h * h * h);
      sq += j * j;
    }
    jerk2 += sq * h;
  }
  // the integral covers (t_1.5, t_n−2.5); the ends' missing 2h are negligible at fine sampling
  const double dj = m.peakSpeed > 0 ? std::pow(m.duration, 3) / (m.peakSpeed * m.peakSpeed) * jerk2 : 0;
  m.logDimensionlessJerk = dj > 0 ? -std::log(dj) : 0.0;
  return m;
}

}  // namespace causact
