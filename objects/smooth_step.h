// The quintic smooth step shared by the contact laws (friction's Stribeck curve, the
// fillets' curvature blend).
#pragma once

#include <algorithm>

namespace causact {

/// 0 → 1 on x ∈ [0, 1] (clamped outside), quintic with zero first and second derivatives
/// at both ends.
inline double smoothStep5(double x) {
  x = std::clamp(x, 0.0, 1.0);
  const double x3 = x * x * x;
  return x3 * (10 + x * (6 * x - 15));
}

}  // namespace causact
