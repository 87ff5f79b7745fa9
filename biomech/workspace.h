// The region of the table the arm can act on, frame W.
#pragma once

#include <cmath>
#include <sstream>
#include <string>

namespace causact {

/// An annular sector of the table centred below the shoulder: the locations
/// where an object can be placed and still be touched by the hand.
struct TableWorkspace {
  /// Horizontal distance from below the shoulder [m], about the nearest the palm reaches
  /// the cylinder; the seen and unseen locations lie inside the region
  /// (choice measured: docs/experiments.md, "workspace inner radius").
  double minRadius = 0.28;
  double maxRadius = 0.50;    ///< [m]
  double minAzimuth = -0.75;  ///< from W x toward W y (left positive) [rad]
  double maxAzimuth = 0.90;   ///< [rad]

  bool contains(double x, double y) const {
    const double r = std::hypot(x, y);
    const double a = std::atan2(y, x);
    return r >= minRadius && r <= maxRadius && a >= minAzimuth && a <= maxAzimuth;
  }
  /// Human-readable bounds for error messages.
  std::string describe() const {
    std::ostringstream s;
    s << "distance from below the shoulder in [" << minRadius << ", " << maxRadius
      << "] m and azimuth in [" << minAzimuth << ", " << maxAzimuth << "] rad";
    return s.str();
  }
};

}  // namespace causact
