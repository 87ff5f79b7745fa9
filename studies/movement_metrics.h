// How a hand movement looks, from its palm path sampled in time, for comparing learned with
// optimal movements: path length and its ratio to the straight line, the largest deviation from
// that line, peak speed, the number of speed peaks, and the log dimensionless jerk of Hogan &
// Sternad (2009), "Sensitivity of smoothness measures to movement duration, amplitude, and
// arrests", Journal of Motor Behavior 41(6). Speeds and jerks are central differences of the
// positions, so sample a learned and an optimal path alike.
#pragma once

#include <array>
#include <vector>

namespace causact {

struct MovementMetrics {
  double duration = 0;         ///< [s]
  double pathLength = 0;       ///< Σ |Δp| [m]
  double straightDistance = 0; ///< |p(T) − p(0)| [m]
  double pathRatio = 0;        ///< pathLength / straightDistance [1] (0 if no distance)
  double maxDeviation = 0;     ///< largest distance from the segment p(0)–p(T) [m]
  double peakSpeed = 0;        ///< [m/s]
  int speedPeaks = 0;          ///< local maxima of speed with prominence ≥ kPeakProminence·peak
  /// −ln( T³ / v_peak² · ∫ |d³p/dt³|² dt ) [1]: 0 is very smooth; the minimum-jerk reach gives
  /// −ln(720/1.875²) ≈ −5.32, and less smooth movements give more negative values.
  double logDimensionlessJerk = 0;
};

/// A speed maximum counts as a peak when it rises this share of the peak speed above the deepest
/// speed on each side before a higher maximum (its prominence; one side for a maximum at the
/// first or last sample).
inline constexpr double kPeakProminence = 0.1;

/// Metrics of the path `p` sampled at times `t` (at least 7 samples, strictly increasing; uniform
/// spacing is assumed for the differences).
/// @throws std::invalid_argument for fewer samples or mismatched sizes.
MovementMetrics calcMovementMetrics(const std::vector<double>& t,
                                    const std::vector<std::array<double, 3>>& p);

/// Speed at each sample by central differences (one-sided at the ends) [m/s].
std::vector<double> calcSpeeds(const std::vector<double>& t,
                               const std::vector<std::array<double, 3>>& p);

}  // namespace causact
