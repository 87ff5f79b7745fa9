// Rigid-body parameters of the 3-DOF arm, readable without Simbody.
//
// Segment lengths, masses, centre-of-mass positions and radii of gyration are
// the anthropometric fractions of Winter, D. A. (2009), "Biomechanics and Motor
// Control of Human Movement", 4th ed., Wiley, Table 4.1 (after Dempster 1955),
// applied to a body of height 1.75 m and mass 70 kg. Code outside Simbody
// (the optimal-trajectory baselines) reads the same struct.
#pragma once

#include <array>

namespace causact {

/// One rigid segment; its frame has x along the segment from the proximal joint.
struct SegmentParameters {
  double length = 0.0;             ///< proximal to distal joint [m]
  double mass = 0.0;               ///< [kg]
  double comFraction = 0.0;        ///< centre of mass from the proximal joint / length [-]
  double gyrationFraction = 0.0;   ///< radius of gyration about the COM / length [-]
  double radius = 0.0;             ///< drawing and contact radius of the limb [m]

  double comDistance() const { return comFraction * length; }       ///< [m]
  double inertiaAboutCom() const {                                  ///< transverse [kg·m²]
    const double k = gyrationFraction * length;
    return mass * k * k;
  }
};

/// Arm joint coordinates q = (shoulder azimuth, shoulder pitch, elbow flexion).
///
/// Conventions (frame W: x forward, y left, z up):
/// - q[0] shoulder azimuth: rotation about W z; positive swings the arm left [rad].
/// - q[1] shoulder pitch: rotation about the rotated y axis; positive lowers
///   the upper arm below the horizontal [rad].
/// - q[2] elbow flexion: positive raises the forearm relative to the upper arm,
///   0 is a straight arm [rad].
/// At q = 0 the straight arm points horizontally along W x.
using ArmAngles = std::array<double, 3>;

/// Joint range of one arm coordinate; a compliant stop acts outside it.
struct JointRange {
  double low = 0.0;   ///< [rad]
  double high = 0.0;  ///< [rad]
};

/// Everything about the arm that a dynamics model needs.
struct ArmParameters {
  /// Shoulder joint centre in W [m]: above the table origin (an infant in a
  /// high chair sits with the shoulder well above the table top).
  std::array<double, 3> shoulder_W{0.0, 0.0, 0.40};

  // Winter (2009) Table 4.1, H = 1.75 m, M = 70 kg:
  //   upper arm 0.186 H, 0.028 M, COM 0.436, gyration 0.322 (about COM);
  //   forearm 0.146 H, 0.016 M, COM 0.430, gyration 0.303.
  SegmentParameters upperArm{0.186 * 1.75, 0.028 * 70.0, 0.436, 0.322, 0.045};
  SegmentParameters forearm{0.146 * 1.75, 0.016 * 70.0, 0.430, 0.303, 0.035};

  /// Joint ranges [rad]: azimuth, pitch, elbow. Pitch reaches 2.0 rad, the upper arm
  /// 25° behind the vertical (shoulder extension is ~50° in adults), so perturbations that
  /// lower the arm at the near locations stay in range
  /// (choice measured: docs/experiments.md, "shoulder pitch range").
  std::array<JointRange, 3> range{{{-1.05, 1.40}, {-0.50, 2.00}, {0.0, 2.50}}};
  double stopStiffness = 200.0;   ///< joint-limit stop stiffness [N·m/rad]
  double stopDissipation = 1.0;   ///< Hunt-Crossley-like stop dissipation [s/rad]
  /// Passive joint viscosity of shoulder and elbow [N·m·s/rad].
  double jointDamping = 0.05;

  /// Rest posture at the start of every trial [rad]: the hand raised at the
  /// right side of the body, above the table and out of the eye's view of
  /// the workspace.
  ArmAngles rest{-0.95, 0.55, 2.20};
};

}  // namespace causact
