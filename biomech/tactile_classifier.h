// Hand-defined tactile pattern classes of a trial (paper §1.2, §2.3.2).
//
// Touch is any contact; grasp is stable contact within an opposition surface
// of the hand; slap is transitory contact with the open palm; punch is
// forceful contact with the knuckles. The classes are defined by hand, as in
// the paper, from the taxel time series alone; every threshold below is a
// documented parameter.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "biomech/tactile_frame.h"

namespace causact {

enum class TactileClass { None, Touch, Grasp, Slap, Punch };

/// "none", "touch", "grasp", "slap", "punch".
const char* toString(TactileClass c);
/// Inverse of toString; throws std::invalid_argument naming the text.
TactileClass parseTactileClass(const std::string& s);

/// Thresholds of the tactile classes.
struct TactileParameters {
  // Touch score: the skin-class weights averaged over the regions in contact, each by its
  // share of the hand's contact force, times that force saturated at touchForceScale
  // (touchScore()). Pads rank above palm above back; a pad press beside a harder press of
  // the backs of the fingers scores as mostly a back touch (docs/world-revisions.md,
  // "touch score over the whole hand").
  double padWeight = 1.0;       ///< distal fingerpads and tips [-]
  double phalanxWeight = 0.8;   ///< proximal phalanx pads [-]
  double palmWeight = 0.5;      ///< [-]
  double knuckleWeight = 0.3;   ///< [-]
  double backWeight = 0.25;     ///< [-]
  /// The hand's contact force at which the touch saturates [N]. The reach stage logs the
  /// posture of a trial's best touch, the first sample at the maximum
  /// (choice measured: docs/experiments.md, "touch force scale").
  double touchForceScale = 1.0;

  // Grasp: the thumb (pad or proximal pad) and a finger (pad or proximal pad)
  // press in opposition, held. Score = ½·min(1, hold / (2·graspHoldTime)) +
  // ½·min(1, mean squeeze over the longest hold / graspForceScale), where the
  // squeeze of a sample is the weaker side of its best opposed pair
  // (choice measured: docs/experiments.md, "grasp hold saturation").
  double graspMinForce = 0.3;      ///< each side of the opposition [N]
  double graspOppositionCos = -0.5;///< cos of the angle between their pushes must be below [-]
  double graspHoldTime = 0.15;     ///< continuous opposition needed [s]
  double graspForceScale = 2.0;    ///< squeeze at which the score saturates [N]

  // Slap: a palm contact episode (consecutive samples with palm force) that is
  // brief and strong, with the knuckles silent during the episode.
  double slapMinPalmForce = 1.5;   ///< peak palm force [N]
  double slapMaxDuration = 0.12;   ///< longest episode that is still transitory [s]
  /// Peak palm force at which the score saturates [N]; the arm strikes hard
  /// (choice measured: docs/experiments.md, "slap and punch force scales").
  double slapForceScale = 200.0;

  // Punch: forceful knuckle contact.
  double punchMinForce = 4.0;      ///< peak knuckle force [N]
  /// Peak knuckle force at which the score saturates [N]
  /// (choice measured: docs/experiments.md, "slap and punch force scales").
  double punchForceScale = 80.0;
};

/// Result of classifying one trial.
struct TactileOutcome {
  TactileClass winner = TactileClass::None;  ///< the single winning class
  double score = 0.0;                        ///< the winner's score [0, 1]
  double touchScore = 0.0;                   ///< best per-sample touch score [0, 1]
  int bestTouchSample = -1;                  ///< sample with the best touch score
  double firstContactTime = -1.0;            ///< first sample with any contact [s], −1 if none
  /// Score of every rich class that occurred (0 if it did not): grasp, slap, punch.
  std::array<double, 3> richScores{0.0, 0.0, 0.0};
  /// Longest continuous thumb–finger opposition, whether or not it lasted graspHoldTime,
  /// so a near-grasp shows how short it fell [s].
  double graspHold = 0.0;
  /// Mean squeeze over that longest opposition, 0 if there was none [N].
  double graspSqueeze = 0.0;
};

/// Touch score of one sample: min(1, F / scale) · Σ_r w_r F_r / F, where F_r is region r's
/// force, F = Σ_r F_r the hand's contact force [N] and w_r the region's skin-class weight.
/// One region in contact scores w_r · min(1, F_r / scale). It is 1 only for distal pads alone
/// pressing with ≥ scale in all (docs/world-revisions.md, "touch score over the whole hand").
double touchScore(const std::vector<SkinRegion>& regions, const TactileFrame& frame,
                  const TactileParameters& p);

/// Classifies a trial's skin time series (frames in time order). Rich classes
/// that occur compete by score; the best wins. Otherwise any contact is touch.
/// @throws std::invalid_argument if a frame's sizes do not match `regions`.
TactileOutcome classifyTactile(const std::vector<SkinRegion>& regions,
                               const std::vector<TactileFrame>& frames,
                               const TactileParameters& p = {});

}  // namespace causact
