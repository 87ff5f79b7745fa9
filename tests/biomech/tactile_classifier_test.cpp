// The hand-defined tactile classes on synthetic skin time series over the real region list.
#include "biomech/tactile_classifier.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "biomech/hand_parameters.h"
#include "biomech/taxel_layout.h"

namespace causact {
namespace {

using Vec = std::array<double, 3>;

constexpr double kDt = 0.002;  // sample spacing [s]

const TaxelLayout& layout() {
  static const TaxelLayout l = makeTaxelLayout(HandParameters{});
  return l;
}
const std::vector<SkinRegion>& regions() { return layout().regions; }

int region(const std::string& name) {
  const int r = layout().regionIndex(name);
  if (r < 0) throw std::runtime_error("no region " + name);
  return r;
}

TactileFrame emptyFrame(double t) {
  TactileFrame f;
  f.t = t;
  f.taxelForce.assign(layout().taxels.size(), 0.0);
  f.regionForce.assign(regions().size(), 0.0);
  f.regionPush.assign(regions().size(), Vec{0.0, 0.0, 0.0});
  return f;
}

Vec unit(const Vec& v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}

/// Adds a contact of normal force `force` on `name`, pushing the region along `dir`.
void press(TactileFrame& f, const std::string& name, double force, const Vec& dir = {0, 0, 1}) {
  const int r = region(name);
  const Vec u = unit(dir);
  f.regionForce[r] += force;
  for (int i = 0; i < 3; ++i) f.regionPush[r][i] += force * u[i];
  // spread over the region's taxels, so taxelForce is consistent with regionForce
  int n = 0;
  for (const TaxelSpec& t : layout().taxels) n += t.region == r;
  for (std::size_t k = 0; k < layout().taxels.size(); ++k)
    if (layout().taxels[k].region == r) f.taxelForce[k] += force / n;
}

/// A trial of `duration` seconds sampled at kDt; `contact(frame)` adds what touches at frame.t.
using Contact = std::function<void(TactileFrame&)>;
std::vector<TactileFrame> trial(double duration, const Contact& contact) {
  std::vector<TactileFrame> frames;
  const int n = static_cast<int>(std::lround(duration / kDt));
  for (int i = 0; i < n; ++i) {
    TactileFrame f = emptyFrame(i * kDt);
    if (contact) contact(f);
    frames.push_back(std::move(f));
  }
  return frames;
}

/// True for t in the episode [start, start + length) on the sample grid.
bool during(double t, double start, double length) {
  return t >= start - 0.25 * kDt && t < start + length - 0.25 * kDt;
}

/// Concatenation of episodes: every contact applies to each frame.
Contact both(Contact a, Contact b) {
  return [a, b](TactileFrame& f) {
    a(f);
    b(f);
  };
}

void expectScoresInUnitRange(const TactileOutcome& o) {
  EXPECT_GE(o.score, 0.0);
  EXPECT_LE(o.score, 1.0);
  EXPECT_GE(o.touchScore, 0.0);
  EXPECT_LE(o.touchScore, 1.0);
  for (double s : o.richScores) {
    EXPECT_GE(s, 0.0);
    EXPECT_LE(s, 1.0);
  }
}

const TactileParameters P{};

// --- episodes built from the documented thresholds -----------------------------------------

/// Thumb pad against index pad, pushing toward each other, from `start` for `hold` s.
Contact opposedPinch(double start, double hold, double force, const Vec& fingerDir = {0, 0, -1}) {
  return [=](TactileFrame& f) {
    if (!during(f.t, start, hold)) return;
    press(f, "thumb_pad", force, {0, 0, 1});
    press(f, "index_pad", force, fingerDir);
  };
}

/// A palm contact episode of constant force.
Contact palmEpisode(double start, double length, double force) {
  return [=](TactileFrame& f) {
    if (during(f.t, start, length)) press(f, "palm", force, {0, 0, 1});
  };
}

Contact knuckleEpisode(double start, double length, double force) {
  return [=](TactileFrame& f) {
    if (during(f.t, start, length)) press(f, "knuckles", force, {-1, 0, 0});
  };
}

// --- layout assumptions ---------------------------------------------------------------------

TEST(TactileClassifierTest, RegionListIsWhatTheTestsAssume) {
  const HandParameters hand;
  ASSERT_EQ(hand.digits.front().name, "thumb");
  for (std::size_t d = 0; d < hand.digits.size(); ++d) {
    const int pad = region(hand.digits[d].name + "_pad");
    const int prox = region(hand.digits[d].name + "_proximal");
    EXPECT_EQ(regions()[pad].skin, SkinClass::Pad);
    EXPECT_EQ(regions()[pad].digit, static_cast<int>(d));
    EXPECT_EQ(regions()[prox].skin, SkinClass::Phalanx);
    EXPECT_EQ(regions()[prox].digit, static_cast<int>(d));
  }
  EXPECT_EQ(regions()[region("palm")].skin, SkinClass::Palm);
  EXPECT_EQ(regions()[region("knuckles")].skin, SkinClass::Knuckle);
  EXPECT_EQ(regions()[region("back")].skin, SkinClass::Back);
}

// --- touch score ----------------------------------------------------------------------------

TEST(TactileClassifierTest, TouchScoreRanksPadAbovePalmAboveBackAtEqualForce) {
  for (double force : {0.2 * P.touchForceScale, 0.7 * P.touchForceScale, 5.0 * P.touchForceScale}) {
    SCOPED_TRACE(force);
    auto scoreOf = [&](const std::string& name) {
      TactileFrame f = emptyFrame(0.0);
      press(f, name, force);
      return touchScore(regions(), f, P);
    };
    const double pad = scoreOf("index_pad");
    const double thumbPad = scoreOf("thumb_pad");
    const double proximal = scoreOf("middle_proximal");
    const double palm = scoreOf("palm");
    const double knuckles = scoreOf("knuckles");
    const double back = scoreOf("back");
    EXPECT_GT(pad, palm);
    EXPECT_GT(palm, back);
    EXPECT_GT(pad, proximal);
    EXPECT_GT(proximal, palm);
    EXPECT_GT(palm, knuckles);
    EXPECT_GT(knuckles, back);
    EXPECT_DOUBLE_EQ(thumbPad, pad);
    // documented definition: weight × min(1, F / touchForceScale)
    const double sat = std::min(1.0, force / P.touchForceScale);
    EXPECT_DOUBLE_EQ(pad, P.padWeight * sat);
    EXPECT_DOUBLE_EQ(proximal, P.phalanxWeight * sat);
    EXPECT_DOUBLE_EQ(palm, P.palmWeight * sat);
    EXPECT_DOUBLE_EQ(knuckles, P.knuckleWeight * sat);
    EXPECT_DOUBLE_EQ(back, P.backWeight * sat);
  }
}

TEST(TactileClassifierTest, TouchScoreIsTheForceShareWeightedSkinClass) {
  // documented definition (world revision 10): min(1, F / scale) · Σ w_r F_r / F
  TactileFrame f = emptyFrame(0.0);
  press(f, "palm", 0.5 * P.touchForceScale);
  press(f, "back", 0.5 * P.touchForceScale);
  press(f, "ring_pad", 0.1 * P.touchForceScale);
  // F = 1.1 scale, saturated; weights by force share 0.5/1.1, 0.5/1.1, 0.1/1.1
  const double expected = (P.palmWeight * 0.5 + P.backWeight * 0.5 + P.padWeight * 0.1) / 1.1;
  EXPECT_DOUBLE_EQ(touchScore(regions(), f, P), expected);
  EXPECT_DOUBLE_EQ(touchScore(regions(), emptyFrame(0.0), P), 0.0);

  // below saturation the total force scales it: two pads at 0.3 scale each score 0.6
  TactileFrame light = emptyFrame(0.0);
  press(light, "index_pad", 0.3 * P.touchForceScale);
  press(light, "middle_pad", 0.3 * P.touchForceScale);
  EXPECT_DOUBLE_EQ(touchScore(regions(), light, P), P.padWeight * 0.6);

  // a firm pad press beside a harder press of the finger backs is mostly a back touch
  // (3.3 and 13.9 N: the reach posture of docs/world-revisions.md, "Revision 10: which touch
  // the reach stage learns from")
  TactileFrame mixed = emptyFrame(0.0);
  press(mixed, "index_pad", 3.3 * P.touchForceScale);
  press(mixed, "digit_backs", 13.9 * P.touchForceScale);
  const double mixedScore = touchScore(regions(), mixed, P);
  EXPECT_NEAR(mixedScore, (P.padWeight * 3.3 + P.backWeight * 13.9) / 17.2, 1e-12);
  EXPECT_LT(mixedScore, P.palmWeight);
  TactileFrame clean = emptyFrame(0.0);
  press(clean, "index_pad", 3.3 * P.touchForceScale);
  EXPECT_DOUBLE_EQ(touchScore(regions(), clean, P), 1.0);
}

TEST(TactileClassifierTest, SingleGentleContactIsTouchWithItsBestSample) {
  // a palm touch whose force ramps up to a peak and back down
  const double start = 0.1, length = 0.3, peak = 0.8 * P.touchForceScale;
  const auto frames = trial(0.6, [&](TactileFrame& f) {
    if (!during(f.t, start, length)) return;
    const double s = std::sin(std::acos(-1.0) * (f.t - start + kDt) / (length + kDt));
    press(f, "palm", std::max(1e-6, peak * s));
  });
  const TactileOutcome o = classifyTactile(regions(), frames, P);
  EXPECT_EQ(o.winner, TactileClass::Touch);
  EXPECT_NEAR(o.firstContactTime, start, 1e-9);
  ASSERT_GE(o.bestTouchSample, 0);
  EXPECT_NEAR(frames[o.bestTouchSample].t, start + 0.5 * length, 2 * kDt);
  EXPECT_NEAR(o.touchScore, P.palmWeight * peak / P.touchForceScale, 1e-3);
  EXPECT_DOUBLE_EQ(o.score, o.touchScore);
  for (double s : o.richScores) EXPECT_EQ(s, 0.0);
  expectScoresInUnitRange(o);
}

// --- none -----------------------------------------------------------------------------------

TEST(TactileClassifierTest, NoFramesIsNone) {
  const TactileOutcome o = classifyTactile(regions(), {}, P);
  EXPECT_EQ(o.winner, TactileClass::None);
  EXPECT_EQ(o.firstContactTime, -1.0);
  EXPECT_EQ(o.score, 0.0);
  EXPECT_EQ(o.touchScore, 0.0);
  EXPECT_EQ(o.bestTouchSample, -1);
  for (double s : o.richScores) EXPECT_EQ(s, 0.0);
}

TEST(TactileClassifierTest, ZeroForcesAreNone) {
  const auto frames = trial(0.5, {});
  ASSERT_EQ(frames.size(), 250u);
  const TactileOutcome o = classifyTactile(regions(), frames, P);
  EXPECT_EQ(o.winner, TactileClass::None);
  EXPECT_EQ(o.firstContactTime, -1.0);
  EXPECT_EQ(o.score, 0.0);
  EXPECT_EQ(o.touchScore, 0.0);
  EXPECT_EQ(o.bestTouchSample, -1);
  for (double s : o.richScores) EXPECT_EQ(s, 0.0);
}

// --- grasp ----------------------------------------------------------------------------------

TEST(TactileClassifierTest, OpposedPinchHeldLongerThanHoldTimeIsGrasp) {
  const double force = 2.0 * P.graspMinForce;
  const double start = 0.05, hold = P.graspHoldTime + 10 * kDt;
  const auto frames = trial(start + hold + 0.1, opposedPinch(start, hold, force));
  const TactileOutcome o = classifyTactile(regions(), frames, P);
  EXPECT_EQ(o.winner, TactileClass::Grasp);
  EXPECT_GT(o.richScores[0], 0.0);
  EXPECT_DOUBLE_EQ(o.score, o.richScores[0]);
  EXPECT_EQ(o.richScores[1], 0.0);
  EXPECT_EQ(o.richScores[2], 0.0);
  EXPECT_NEAR(o.firstContactTime, start, 1e-9);
  expectScoresInUnitRange(o);
}

TEST(TactileClassifierTest, ProximalPadsOppositionIsGraspToo) {
  // "the thumb (pad or proximal pad) and a finger (pad or proximal pad)"
  const double force = 2.0 * P.graspMinForce;
  const double start = 0.05, hold = P.graspHoldTime + 10 * kDt;
  const auto frames = trial(start + hold + 0.1, [&](TactileFrame& f) {
    if (!during(f.t, start, hold)) return;
    press(f, "thumb_proximal", force, {0, 1, 0});
    press(f, "ring_proximal", force, {0, -1, 0});
  });
  EXPECT_EQ(classifyTactile(regions(), frames, P).winner, TactileClass::Grasp);
}

TEST(TactileClassifierTest, OpposedPinchHeldShorterThanHoldTimeIsNotGrasp) {
  const double force = 2.0 * P.graspMinForce;
  const double start = 0.05, hold = P.graspHoldTime - 10 * kDt;
  const auto frames = trial(start + hold + 0.1, opposedPinch(start, hold, force));
  const TactileOutcome o = classifyTactile(regions(), frames, P);
  EXPECT_NE(o.winner, TactileClass::Grasp);
  EXPECT_EQ(o.winner, TactileClass::Touch);
  EXPECT_EQ(o.richScores[0], 0.0);
  expectScoresInUnitRange(o);
}

TEST(TactileClassifierTest, TwoShortPinchesDoNotAddUpToAGrasp) {
  // the opposition must be continuous: two holds of 0.6 × graspHoldTime with a gap
  const double force = 2.0 * P.graspMinForce;
  const double hold = 0.6 * P.graspHoldTime;
  const auto frames = trial(0.1 + 2 * hold + 0.05 + 0.1,
                            both(opposedPinch(0.05, hold, force),
                                 opposedPinch(0.05 + hold + 0.05, hold, force)));
  const TactileOutcome o = classifyTactile(regions(), frames, P);
  EXPECT_NE(o.winner, TactileClass::Grasp);
  EXPECT_EQ(o.richScores[0], 0.0);
}

TEST(TactileClassifierTest, ANearGraspReportsHowLongItsOppositionLastedAndItsSqueeze) {
  // a pinch too short to be a grasp still reports its hold and squeeze, and two short
  // pinches report the longer one, not their sum
  const double force = 2.0 * P.graspMinForce;
  const double first = 0.3 * P.graspHoldTime, second = 0.6 * P.graspHoldTime;
  const auto frames = trial(0.1 + first + second + 0.05 + 0.1,
                            both(opposedPinch(0.05, first, force, {0, 0, -1}),
                                 opposedPinch(0.05 + first + 0.05, second, force, {0, 0, -1})));
  const TactileOutcome o = classifyTactile(regions(), frames, P);
  EXPECT_NE(o.winner, TactileClass::Grasp);
  EXPECT_NEAR(o.graspHold, second, 1.01 * kDt);
  EXPECT_NEAR(o.graspSqueeze, force, 1e-12);
}

TEST(TactileClassifierTest, NoOppositionMeansNoGraspHold) {
  const auto frames = trial(0.3, [&](TactileFrame& f) {
    if (during(f.t, 0.05, 0.2)) press(f, "thumb_pad", 1.0, {0, 0, 1});
  });
  const TactileOutcome o = classifyTactile(regions(), frames, P);
  EXPECT_EQ(o.graspHold, 0.0);
  EXPECT_EQ(o.graspSqueeze, 0.0);
}

TEST(TactileClassifierTest, SamePushDirectionIsNotGrasp) {
  const double force = 2.0 * P.graspMinForce;
  const double start = 0.05, hold = P.graspHoldTime + 10 * kDt;
  // the finger pushes the same way as the thumb: no opposition
  const auto frames = trial(start + hold + 0.1, opposedPinch(start, hold, force, {0, 0, 1}));
  const TactileOutcome o = classifyTactile(regions(), frames, P);
  EXPECT_NE(o.winner, TactileClass::Grasp);
  EXPECT_EQ(o.winner, TactileClass::Touch);
  EXPECT_EQ(o.richScores[0], 0.0);
}

TEST(TactileClassifierTest, OppositionAngleThresholdIsGraspOppositionCos) {
  const double force = 2.0 * P.graspMinForce;
  const double start = 0.05, hold = P.graspHoldTime + 10 * kDt;
  // thumb pushes +z; the finger's push at angle θ to it, cos θ just either side of the threshold
  auto outcomeAtCos = [&](double c) {
    const Vec dir{std::sqrt(1 - c * c), 0.0, c};
    return classifyTactile(regions(), trial(start + hold + 0.1, opposedPinch(start, hold, force, dir)), P);
  };
  EXPECT_EQ(outcomeAtCos(P.graspOppositionCos - 0.05).winner, TactileClass::Grasp);
  EXPECT_NE(outcomeAtCos(P.graspOppositionCos + 0.05).winner, TactileClass::Grasp);
  EXPECT_NE(outcomeAtCos(0.0).winner, TactileClass::Grasp);  // perpendicular
}

TEST(TactileClassifierTest, OppositionBelowGraspMinForceIsNotGrasp) {
  const double start = 0.05, hold = P.graspHoldTime + 10 * kDt;
  const auto frames = trial(start + hold + 0.1, [&](TactileFrame& f) {
    if (!during(f.t, start, hold)) return;
    press(f, "thumb_pad", 4.0 * P.graspMinForce, {0, 0, 1});
    press(f, "index_pad", 0.5 * P.graspMinForce, {0, 0, -1});
  });
  EXPECT_NE(classifyTactile(regions(), frames, P).winner, TactileClass::Grasp);
}

TEST(TactileClassifierTest, FingersWithoutTheThumbAreNotGrasp) {
  const double force = 2.0 * P.graspMinForce;
  const double start = 0.05, hold = P.graspHoldTime + 10 * kDt;
  const auto frames = trial(start + hold + 0.1, [&](TactileFrame& f) {
    if (!during(f.t, start, hold)) return;
    press(f, "index_pad", force, {0, 0, 1});
    press(f, "ring_pad", force, {0, 0, -1});
  });
  EXPECT_NE(classifyTactile(regions(), frames, P).winner, TactileClass::Grasp);
}

TEST(TactileClassifierTest, GraspScoreGrowsWithSqueeze) {
  const double start = 0.05, hold = P.graspHoldTime + 10 * kDt;
  auto scoreAt = [&](double force) {
    const TactileOutcome o =
        classifyTactile(regions(), trial(start + hold + 0.1, opposedPinch(start, hold, force)), P);
    EXPECT_EQ(o.winner, TactileClass::Grasp);
    return o.richScores[0];
  };
  EXPECT_LT(scoreAt(1.2 * P.graspMinForce), scoreAt(0.9 * P.graspForceScale));
}

// --- slap -----------------------------------------------------------------------------------

TEST(TactileClassifierTest, BriefStrongPalmEpisodeIsSlap) {
  const double peak = 1.5 * P.slapMinPalmForce;
  const double start = 0.1, length = 0.5 * P.slapMaxDuration;
  const auto frames = trial(0.5, palmEpisode(start, length, peak));
  const TactileOutcome o = classifyTactile(regions(), frames, P);
  EXPECT_EQ(o.winner, TactileClass::Slap);
  EXPECT_NEAR(o.score, std::min(1.0, peak / P.slapForceScale), 1e-12);
  EXPECT_DOUBLE_EQ(o.score, o.richScores[1]);
  EXPECT_EQ(o.richScores[0], 0.0);
  EXPECT_EQ(o.richScores[2], 0.0);
  EXPECT_NEAR(o.firstContactTime, start, 1e-9);
  expectScoresInUnitRange(o);
}

TEST(TactileClassifierTest, SlapAtTheEndOfTheRecordIsStillSlap) {
  const double peak = 1.5 * P.slapMinPalmForce;
  const double length = 0.5 * P.slapMaxDuration;
  const double duration = 0.3;
  const auto frames = trial(duration, palmEpisode(duration - length, length + kDt, peak));
  EXPECT_EQ(classifyTactile(regions(), frames, P).winner, TactileClass::Slap);
}

TEST(TactileClassifierTest, StrongPalmEpisodeLongerThanSlapMaxDurationIsNotSlap) {
  const double peak = 1.5 * P.slapMinPalmForce;
  const auto frames = trial(0.6, palmEpisode(0.1, P.slapMaxDuration + 10 * kDt, peak));
  const TactileOutcome o = classifyTactile(regions(), frames, P);
  EXPECT_NE(o.winner, TactileClass::Slap);
  EXPECT_EQ(o.winner, TactileClass::Touch);
  EXPECT_EQ(o.richScores[1], 0.0);
}

TEST(TactileClassifierTest, BriefWeakPalmEpisodeIsNotSlap) {
  const auto frames =
      trial(0.5, palmEpisode(0.1, 0.5 * P.slapMaxDuration, 0.7 * P.slapMinPalmForce));
  const TactileOutcome o = classifyTactile(regions(), frames, P);
  EXPECT_EQ(o.winner, TactileClass::Touch);
  EXPECT_EQ(o.richScores[1], 0.0);
}

TEST(TactileClassifierTest, BriefStrongPalmEpisodeWithKnucklesIsNotSlap) {
  const double peak = 1.5 * P.slapMinPalmForce;
  const double start = 0.1, length = 0.5 * P.slapMaxDuration;
  // the knuckles touch (below a punch) in the middle of the palm episode
  const auto frames = trial(0.5, both(palmEpisode(start, length, peak),
                                      knuckleEpisode(start + 0.25 * length, 0.5 * length,
                                                     0.5 * P.punchMinForce)));
  const TactileOutcome o = classifyTactile(regions(), frames, P);
  EXPECT_NE(o.winner, TactileClass::Slap);
  EXPECT_EQ(o.winner, TactileClass::Touch);
  EXPECT_EQ(o.richScores[1], 0.0);
  EXPECT_EQ(o.richScores[2], 0.0);
}

// --- punch ----------------------------------------------------------------------------------

TEST(TactileClassifierTest, KnucklePeakAtPunchMinForceIsPunch) {
  for (double peak : {P.punchMinForce, 1.25 * P.punchMinForce, 3.0 * P.punchForceScale}) {
    SCOPED_TRACE(peak);
    const auto frames = trial(0.4, knuckleEpisode(0.1, 0.05, peak));
    const TactileOutcome o = classifyTactile(regions(), frames, P);
    EXPECT_EQ(o.winner, TactileClass::Punch);
    EXPECT_NEAR(o.score, std::min(1.0, peak / P.punchForceScale), 1e-12);
    EXPECT_DOUBLE_EQ(o.score, o.richScores[2]);
    expectScoresInUnitRange(o);
  }
}

TEST(TactileClassifierTest, KnucklePeakBelowPunchMinForceIsTouch) {
  const auto frames = trial(0.4, knuckleEpisode(0.1, 0.05, 0.75 * P.punchMinForce));
  const TactileOutcome o = classifyTactile(regions(), frames, P);
  EXPECT_EQ(o.winner, TactileClass::Touch);
  EXPECT_EQ(o.richScores[2], 0.0);
  EXPECT_DOUBLE_EQ(o.score, o.touchScore);
  EXPECT_DOUBLE_EQ(o.touchScore,
                   P.knuckleWeight * std::min(1.0, 0.75 * P.punchMinForce / P.touchForceScale));
}

// --- competition ----------------------------------------------------------------------------

struct Episode {
  const char* label;
  TactileClass cls;
  Contact contact;
};

void expectHigherScoreWins(const Episode& a, const Episode& b, double duration) {
  SCOPED_TRACE(std::string(a.label) + " vs " + b.label);
  const TactileOutcome alone_a = classifyTactile(regions(), trial(duration, a.contact), P);
  const TactileOutcome alone_b = classifyTactile(regions(), trial(duration, b.contact), P);
  ASSERT_EQ(alone_a.winner, a.cls);
  ASSERT_EQ(alone_b.winner, b.cls);
  ASSERT_NE(alone_a.score, alone_b.score);
  const TactileOutcome o = classifyTactile(regions(), trial(duration, both(a.contact, b.contact)), P);
  const bool aWins = alone_a.score > alone_b.score;
  EXPECT_EQ(o.winner, aWins ? a.cls : b.cls);
  EXPECT_DOUBLE_EQ(o.score, std::max(alone_a.score, alone_b.score));
  // both classes are reported as having occurred, with their own scores
  auto slot = [](TactileClass c) { return c == TactileClass::Grasp ? 0 : c == TactileClass::Slap ? 1 : 2; };
  EXPECT_DOUBLE_EQ(o.richScores[slot(a.cls)], alone_a.score);
  EXPECT_DOUBLE_EQ(o.richScores[slot(b.cls)], alone_b.score);
  expectScoresInUnitRange(o);
}

TEST(TactileClassifierTest, WhenTwoRichClassesOccurTheHigherScoreWins) {
  const double longHold = 3.0 * P.graspHoldTime;
  const double shortHold = P.graspHoldTime + 5 * kDt;
  const Episode strongGrasp{"strong grasp", TactileClass::Grasp,
                            opposedPinch(0.05, longHold, 1.5 * P.graspForceScale)};
  const Episode weakGrasp{"weak grasp", TactileClass::Grasp,
                          opposedPinch(0.05, shortHold, 1.1 * P.graspMinForce)};
  const double later = 0.05 + longHold + 0.1;
  const Episode weakPunch{"weak punch", TactileClass::Punch,
                          knuckleEpisode(later, 0.04, P.punchMinForce)};
  const Episode strongPunch{"strong punch", TactileClass::Punch,
                            knuckleEpisode(later, 0.04, P.punchForceScale)};
  const Episode weakSlap{"weak slap", TactileClass::Slap,
                         palmEpisode(later + 0.2, 0.5 * P.slapMaxDuration, P.slapMinPalmForce)};
  const Episode strongSlap{"strong slap", TactileClass::Slap,
                           palmEpisode(later + 0.2, 0.5 * P.slapMaxDuration, P.slapForceScale)};
  const double duration = later + 0.5;

  expectHigherScoreWins(strongGrasp, weakPunch, duration);
  expectHigherScoreWins(weakGrasp, strongPunch, duration);
  expectHigherScoreWins(strongGrasp, weakSlap, duration);
  expectHigherScoreWins(weakGrasp, strongSlap, duration);
  expectHigherScoreWins(weakSlap, strongPunch, duration);
  expectHigherScoreWins(strongSlap, weakPunch, duration);
}

// --- ranges and names -----------------------------------------------------------------------

TEST(TactileClassifierTest, ScoresLieInUnitRangeEvenForHugeForces) {
  const double huge = 1.0e4;
  const std::vector<std::vector<TactileFrame>> trials = {
      trial(0.6, opposedPinch(0.05, 0.5, huge)),
      trial(0.4, palmEpisode(0.1, 0.5 * P.slapMaxDuration, huge)),
      trial(0.4, knuckleEpisode(0.1, 0.05, huge)),
      trial(0.4, [&](TactileFrame& f) {
        for (const SkinRegion& r : regions()) press(f, r.name, huge, {1, 0, 0});
      }),
  };
  for (const auto& frames : trials) {
    const TactileOutcome o = classifyTactile(regions(), frames, P);
    expectScoresInUnitRange(o);
    for (const TactileFrame& f : frames) {
      const double s = touchScore(regions(), f, P);
      EXPECT_GE(s, 0.0);
      EXPECT_LE(s, 1.0);
    }
  }
}

TEST(TactileClassifierTest, ParseTactileClassRoundTripsToString) {
  for (TactileClass c : {TactileClass::None, TactileClass::Touch, TactileClass::Grasp,
                         TactileClass::Slap, TactileClass::Punch})
    EXPECT_EQ(parseTactileClass(toString(c)), c) << toString(c);
  EXPECT_STREQ(toString(TactileClass::None), "none");
  EXPECT_STREQ(toString(TactileClass::Touch), "touch");
  EXPECT_STREQ(toString(TactileClass::Grasp), "grasp");
  EXPECT_STREQ(toString(TactileClass::Slap), "slap");
  EXPECT_STREQ(toString(TactileClass::Punch), "punch");
}

TEST(TactileClassifierTest, ParseTactileClassThrowsOnUnknownText) {
  for (const char* text : {"kick", "", " grasp", "grasp ", "tickle"}) {
    const std::string bad = text;
    try {
      parseTactileClass(bad);
      ADD_FAILURE() << "no throw for '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'" + bad + "'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace causact
