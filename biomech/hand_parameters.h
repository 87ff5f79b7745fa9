// Parameters of the passive compliant hand: palm, thumb, fingers, pads, taxels.
//
// Hand frame H (fixed to the palm): origin at the wrist joint centre, x along
// the hand toward the fingertips, y the palm normal (palmar side is +y), z
// toward the thumb (radial side). At zero wrist angles H is the forearm frame
// shifted to the wrist, so the palm faces the arm's left side.
//
// Whole-hand mass, length and centre of mass follow Winter (2009), Table 4.1
// (hand 0.108 H, 0.006 M, COM 0.506 of wrist-to-knuckle-II, H = 1.75 m,
// M = 70 kg); the split among palm and digits and the digit proportions are
// ours (phalanx lengths in the range reported by Buryanov & Kotiuk 2010).
#pragma once

#include <string>
#include <vector>

namespace causact {

/// A digit: two phalanges on two passive pin joints (spring–damper).
struct DigitParameters {
  std::string name;             ///< "thumb", "index", "middle", "ring"
  double baseX = 0.0;           ///< base joint in H: x [m]
  double baseY = 0.0;           ///< base joint in H: y [m]
  double baseZ = 0.0;           ///< base joint in H: z [m]
  /// Direction of the straight digit in the H x–y plane, from +x toward +y [rad].
  double heading = 0.0;
  /// +1: flexion about +H z (fingers curl toward the palm side, +y);
  /// -1: about −H z (the thumb curls toward the finger pads, +x).
  double flexionSign = 1.0;
  double proximalLength = 0.045;  ///< [m]
  double distalLength = 0.045;    ///< [m] (middle and distal phalanges as one)
  double radius = 0.0085;         ///< [m]
  double proximalMass = 0.018;    ///< [kg]
  double distalMass = 0.012;      ///< [kg]
  double restBase = 1.00;         ///< relaxed flexion of the base joint [rad]
  double restDistal = 0.75;       ///< relaxed flexion of the distal joint [rad]
  double baseStiffness = 0.30;    ///< [N·m/rad]
  double distalStiffness = 0.15;  ///< [N·m/rad]
};

/// The whole passive hand.
struct HandParameters {
  double palmLength = 0.095;     ///< wrist to knuckles, along H x [m]
  double palmWidth = 0.080;      ///< along H z [m]
  double palmThickness = 0.030;  ///< along H y [m]
  double palmMass = 0.30;        ///< [kg]; digits below add 0.12 kg → 0.42 kg = 0.006 M

  /// Wrist: passive universal joint (flexion about H z, then deviation about y).
  double wristStiffness = 4.0;     ///< [N·m/rad]
  double wristDamping = 0.05;      ///< [N·m·s/rad]
  double wristFlexRange = 1.2;     ///< ± flexion/extension before the stop [rad]
  double wristDeviationRange = 0.5;///< ± radial/ulnar deviation before the stop [rad]

  double digitDamping = 0.002;     ///< every digit joint [N·m·s/rad]
  double digitStopStiffness = 5.0; ///< [N·m/rad]
  double digitStopLow = -0.15;     ///< hyperextension limit [rad]
  double digitStopHigh = 1.6;      ///< full flexion limit [rad]

  /// Thumb first, then the fingers from the radial side (+z) to the ulnar side.
  std::vector<DigitParameters> digits{
      // thumb: from the radial edge of the palm, pointing out of the palm
      // toward the finger pads so the relaxed hand is an open C.
      // The relaxed hand is an open C: thumb pad and finger pads face each
      // other across a gap (4.4 cm between pad surfaces) a little narrower than
      // the cylinder (6 cm), so a grasp has to push the digits apart and their
      // springs then squeeze (choice measured: docs/experiments.md, "relaxed hand aperture").
      {"thumb", 0.055, 0.012, 0.030, 1.908, -1.0, 0.040, 0.035, 0.0095, 0.018, 0.012, 0.25, 0.17,
       0.30, 0.15},
      {"index", 0.095, 0.0, 0.026, 0.0, 1.0, 0.045, 0.045, 0.0085, 0.018, 0.012, 1.00, 0.75, 0.30,
       0.15},
      {"middle", 0.095, 0.0, 0.0, 0.0, 1.0, 0.048, 0.048, 0.0085, 0.018, 0.012, 1.00, 0.75, 0.30,
       0.15},
      {"ring", 0.095, 0.0, -0.026, 0.0, 1.0, 0.044, 0.042, 0.0080, 0.018, 0.012, 1.00, 0.75, 0.30,
       0.15},
  };

  // Taxels (spheres that are both contact geometry and pressure sensors).
  double padTaxelRadius = 0.0055;    ///< fingerpad taxel sphere [m]
  double palmTaxelRadius = 0.010;    ///< palm array sphere [m]
  double backTaxelRadius = 0.009;    ///< back-of-hand and knuckle spheres [m]
  /// Force a taxel must carry before it registers, per region [N]: pads are
  /// the most sensitive, palm and back less (paper §2.1).
  double padThreshold = 0.05;
  double palmThreshold = 0.20;
  double backThreshold = 0.30;

  // Skin contact material (Simbody compliant contact: stiffness is pressure
  // per unit strain [Pa], dissipation is Hunt–Crossley [s/m]).
  double padSkinStiffness = 1.0e6;   ///< soft fingerpads [Pa]
  double palmSkinStiffness = 2.0e6;  ///< palm, back and knuckles [Pa]
  /// Fingertip impacts are strongly damped (restitution ~0.3 at 0.3 m/s;
  /// Hunt–Crossley e ≈ 1 − c·v gives c ≈ 2 s/m).
  double skinDissipation = 2.0;      ///< [s/m]
  /// Skin friction (against object surfaces of 0.6 / 0.5 it combines to 0.48 / 0.375,
  /// WorldParameters; skin friction varies widely with moisture and surface, and these are
  /// not measured values); low enough that the cylinder slides along the pads into the C
  /// (docs/world-revisions.md, "skin friction").
  double skinStaticFriction = 0.4;   ///< [-]
  double skinDynamicFriction = 0.3;  ///< [-]

  double mass() const {
    double m = palmMass;
    for (const auto& d : digits) m += d.proximalMass + d.distalMass;
    return m;
  }
};

}  // namespace causact
