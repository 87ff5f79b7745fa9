// The paper's statistics (§3): unpaired t-tests over per-location success rates.
#pragma once

#include <vector>

namespace causact {

/// Result of an unpaired two-sample t-test.
struct TTestResult {
  double t = 0;         ///< t statistic of mean(a) − mean(b)
  double dof = 0;       ///< degrees of freedom
  double pOneSided = 1; ///< P(T ≥ t): evidence that mean(a) > mean(b)
  double pTwoSided = 1; ///< P(|T| ≥ |t|)
};

/// Student's unpaired t-test with pooled variance (the paper's "unpaired
/// t-test"), via Boost.Math's Student t distribution. With fewer than two
/// values in a sample, or zero variance in both, p is 1 (t = 0) or 0 (means
/// differ exactly with no spread).
/// @throws std::invalid_argument if a sample is empty.
TTestResult calcUnpairedTTest(const std::vector<double>& a, const std::vector<double>& b);

/// Paired t-test of a − b (equal lengths, one pair per seed): the one-sample t-test of the
/// differences, n − 1 degrees of freedom; the same degenerate cases as the unpaired test.
/// @throws std::invalid_argument if the samples are empty or of different lengths.
TTestResult calcPairedTTest(const std::vector<double>& a, const std::vector<double>& b);

/// Mean, sample standard deviation and the 95 % confidence interval of the mean (Student's t
/// with n − 1 degrees of freedom; the interval is the mean alone for one value).
struct MeanInterval {
  double mean = 0, sd = 0, low = 0, high = 0;
  int n = 0;
};
/// @throws std::invalid_argument if `values` is empty.
MeanInterval calcMeanInterval(const std::vector<double>& values);

/// Median and quartiles of a sample, by linear interpolation between order statistics
/// (Hyndman & Fan 1996, definition 7: the default of R and numpy).
struct Quartiles {
  double q1 = 0, median = 0, q3 = 0;
  int n = 0;
};
/// @throws std::invalid_argument if `values` is empty.
Quartiles calcQuartiles(std::vector<double> values);

}  // namespace causact
