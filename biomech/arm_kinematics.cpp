#include "biomech/arm_kinematics.h"

#include <cmath>

namespace causact {

// In the arm plane (after the azimuth rotation), the upper arm points along
// e(q1) = (cos q1, −sin q1) (down positive) and the forearm plus half the palm
// along e(q1 − q2); the palmar face is half a palm thickness to the left.

std::array<double, 3> palmCentreAt(const ArmParameters& arm, const HandParameters& hand,
                                   const ArmAngles& q) {
  const double lu = arm.upperArm.length;
  const double l2 = arm.forearm.length + 0.5 * hand.palmLength;
  const double side = 0.5 * hand.palmThickness;
  const double phi = q[1] - q[2];
  const double X = lu * std::cos(q[1]) + l2 * std::cos(phi);
  const double Z = -lu * std::sin(q[1]) - l2 * std::sin(phi);
  const double c = std::cos(q[0]), s = std::sin(q[0]);
  return {arm.shoulder_W[0] + c * X - s * side, arm.shoulder_W[1] + s * X + c * side,
          arm.shoulder_W[2] + Z};
}

std::optional<ArmAngles> solvePalmCentre(const ArmParameters& arm, const HandParameters& hand,
                                         const std::array<double, 3>& p_W) {
  const double lu = arm.upperArm.length;
  const double l2 = arm.forearm.length + 0.5 * hand.palmLength;
  const double side = 0.5 * hand.palmThickness;
  const double dx = p_W[0] - arm.shoulder_W[0];
  const double dy = p_W[1] - arm.shoulder_W[1];
  const double Z = p_W[2] - arm.shoulder_W[2];
  const double horizontal2 = dx * dx + dy * dy - side * side;
  if (horizontal2 <= 0) return std::nullopt;
  const double X = std::sqrt(horizontal2);
  const double azimuth = std::atan2(dy, dx) - std::atan2(side, X);
  const double cosElbow = (X * X + Z * Z - lu * lu - l2 * l2) / (2 * lu * l2);
  if (cosElbow < -1.0 || cosElbow > 1.0) return std::nullopt;
  const double elbow = std::acos(cosElbow);
  const double beta = std::atan2(-Z, X);
  const double gamma = std::atan2(l2 * std::sin(elbow), lu + l2 * std::cos(elbow));
  return ArmAngles{azimuth, beta + gamma, elbow};
}

}  // namespace causact
