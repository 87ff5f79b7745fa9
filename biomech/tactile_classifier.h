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
  // the backs of the fingers scores as mostly a back touch (world revision 10).
  double padWeight = 1.0;       ///< distal fingerpads and tips [-]
  double phalanxWeight = 0.8;   ///< proximal phalanx pads [-]
  double palmWeight = 0.5;      ///< [-]
  double knuckleWeight = 0.3;   ///< [-]
  double backWeight = 0.25;     ///< [-]
  /// Contact force at which the touch saturates [N] (a region's force until world revision
  /// 10, the hand's since). The reach stage logs the posture of a trial's best touch, the
  /// first sample at the maximum. At revision 10, 0.4 N instead of 1 left the reach goals
  /// grasping in plain reaches about as often (README, "Which touch the reach stage learns
  /// from"). At revision 8, 3 N instead of 1 (the firmest pad
  /// press, firm presses weighing more), the reach networks of seeds 1, 3 and 5 touched with
  /// the back of the fingers at 0, 10.8 and 14.2 % of the 40 validation locations' trials
  /// instead of 30.0, 37.5 and 29.2 % (seeds 2 and 4: 0 either way); the simple stages of
  /// seeds 1–5 from them, seen / far validation: 93.8 / 78.1 % against 90.2 / 74.3 % (far
  /// paired differences −20.0 … +22.2 points; README, "Why slaps and grasps carry over ...").
  /// Seeds 6–8 lost 18.9, gained 8.3 and lost 13.0 far points: over eight seeds −0.6, not
  /// taken.
  double touchForceScale = 1.0;

  // Grasp: the thumb (pad or proximal pad) and a finger (pad or proximal pad)
  // press in opposition, held. Score = ½·min(1, hold / (2·graspHoldTime)) +
  // ½·min(1, mean squeeze over the longest hold / graspForceScale), where the
  // squeeze of a sample is the weaker side of its best opposed pair. Longer holds carry
  // over better (README, "Why slaps and grasps carry over ..."), but a hold part saturating
  // at 1 s instead of 2·graspHoldTime did not help the simple stage (world revision 8, six
  // seeds, seen / far validation: 86.3 / 74.5 % against 90.7 / 76.1 %).
  double graspMinForce = 0.3;      ///< each side of the opposition [N]
  double graspOppositionCos = -0.5;///< cos of the angle between their pushes must be below [-]
  double graspHoldTime = 0.15;     ///< continuous opposition needed [s]
  double graspForceScale = 2.0;    ///< squeeze at which the score saturates [N]

  // Slap: a palm contact episode (consecutive samples with palm force) that is
  // brief and strong, with the knuckles silent during the episode.
  double slapMinPalmForce = 1.5;   ///< peak palm force [N]
  double slapMaxDuration = 0.12;   ///< longest episode that is still transitory [s]
  /// Peak at which the score saturates [N]. The arm strikes hard: 25 slaps logged in the
  /// last 600 trials of a simple stage (world revision 6, seed 1), replayed with `causact
  /// trial`, peaked at 3–574 N on the palm (median 124 N). At the earlier 6 N every slap
  /// scored 1, so the score ranked nothing and the rising logging threshold refused none
  /// (see punchForceScale).
  double slapForceScale = 200.0;

  // Punch: forceful knuckle contact.
  double punchMinForce = 4.0;      ///< peak knuckle force [N]
  /// Peak at which the score saturates [N]. 25 logged punches replayed as for
  /// slapForceScale peaked at 6–165 N on the knuckles (median 35 N). At the earlier 12 N
  /// slaps and punches scored 1 and grasps 0.6–0.7, and they filled the simple stage's
  /// 200-item store: it held 7 grasps at the end of that stage (seed 1), none at four of the
  /// six seen locations, though grasps had been found there. With 200 and 80 N, from the
  /// revision-6 reach models, seeds 1–3, seen (5 trials per cell) / 40 validation locations
  /// (3 per cell) [%]: 70.0/54.2, 93.3/77.5, 83.3/64.4 → 80.0/69.4, 86.7/82.2, 84.4/78.9
  /// (means 82.2/65.4 → 83.7/76.8; grasp at validation 30.3 → 50.8).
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
/// pressing with ≥ scale in all. Until world revision 10 it was the best region's
/// w_r · min(1, F_r / scale), which scored a pad press of 3.3 N beside 13.9 N on the backs
/// of the fingers as a full touch (README, "Which touch the reach stage learns from").
double touchScore(const std::vector<SkinRegion>& regions, const TactileFrame& frame,
                  const TactileParameters& p);

/// Classifies a trial's skin time series (frames in time order). Rich classes
/// that occur compete by score; the best wins. Otherwise any contact is touch.
/// @throws std::invalid_argument if a frame's sizes do not match `regions`.
TactileOutcome classifyTactile(const std::vector<SkinRegion>& regions,
                               const std::vector<TactileFrame>& frames,
                               const TactileParameters& p = {});

}  // namespace causact
