#include "biomech/tactile_classifier.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace causact {

const char* toString(TactileClass c) {
  switch (c) {
    case TactileClass::None: return "none";
    case TactileClass::Touch: return "touch";
    case TactileClass::Grasp: return "grasp";
    case TactileClass::Slap: return "slap";
    case TactileClass::Punch: return "punch";
  }
  return "?";
}

TactileClass parseTactileClass(const std::string& s) {
  for (TactileClass c : {TactileClass::None, TactileClass::Touch, TactileClass::Grasp,
                         TactileClass::Slap, TactileClass::Punch})
    if (s == toString(c)) return c;
  throw std::invalid_argument("unknown tactile class '" + s +
                              "' (expected none, touch, grasp, slap or punch)");
}

namespace {

double weightOf(SkinClass c, const TactileParameters& p) {
  switch (c) {
    case SkinClass::Pad: return p.padWeight;
    case SkinClass::Phalanx: return p.phalanxWeight;
    case SkinClass::Palm: return p.palmWeight;
    case SkinClass::Knuckle: return p.knuckleWeight;
    case SkinClass::Back: return p.backWeight;
  }
  return 0.0;
}

using Vec = std::array<double, 3>;

double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

/// Sum of force and push over the regions of one digit (pad + proximal).
struct DigitContact {
  double force = 0.0;
  Vec push{0.0, 0.0, 0.0};
};

std::vector<DigitContact> digitContacts(const std::vector<SkinRegion>& regions,
                                        const TactileFrame& f, int nDigits) {
  std::vector<DigitContact> out(nDigits);
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const SkinRegion& reg = regions[r];
    if (reg.digit < 0 || (reg.skin != SkinClass::Pad && reg.skin != SkinClass::Phalanx)) continue;
    out[reg.digit].force += f.regionForce[r];
    for (int i = 0; i < 3; ++i) out[reg.digit].push[i] += f.regionPush[r][i];
  }
  return out;
}

/// Typical sample spacing [s] (median of the gaps); 0 for < 2 frames.
double sampleSpacing(const std::vector<TactileFrame>& frames) {
  if (frames.size() < 2) return 0.0;
  std::vector<double> gaps;
  for (std::size_t i = 1; i < frames.size(); ++i) gaps.push_back(frames[i].t - frames[i - 1].t);
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  return gaps[gaps.size() / 2];
}

double saturate(double x) { return std::clamp(x, 0.0, 1.0); }

}  // namespace

/// Throws if a frame's sizes do not match the region list.
static void checkFrame(const std::vector<SkinRegion>& regions, const TactileFrame& frame) {
  if (frame.regionForce.size() != regions.size() || frame.regionPush.size() != regions.size())
    throw std::invalid_argument("tactile frame at t = " + std::to_string(frame.t) + " has " +
                                std::to_string(frame.regionForce.size()) + " region forces, expected " +
                                std::to_string(regions.size()));
}

double touchScore(const std::vector<SkinRegion>& regions, const TactileFrame& frame,
                  const TactileParameters& p) {
  checkFrame(regions, frame);
  double total = 0.0, weighted = 0.0;  // [N]
  for (std::size_t r = 0; r < regions.size(); ++r)
    if (frame.regionForce[r] > 0.0) {
      total += frame.regionForce[r];
      weighted += weightOf(regions[r].skin, p) * frame.regionForce[r];
    }
  return total > 0.0 ? saturate(total / p.touchForceScale) * weighted / total : 0.0;
}

TactileOutcome classifyTactile(const std::vector<SkinRegion>& regions,
                               const std::vector<TactileFrame>& frames,
                               const TactileParameters& p) {
  TactileOutcome out;
  if (frames.empty()) return out;
  for (const TactileFrame& f : frames) checkFrame(regions, f);
  const double dt = sampleSpacing(frames);

  int nDigits = 0, thumb = -1, palm = -1;
  std::vector<int> knuckleRegions;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    nDigits = std::max(nDigits, regions[r].digit + 1);
    if (regions[r].skin == SkinClass::Palm) palm = static_cast<int>(r);
    if (regions[r].skin == SkinClass::Knuckle) knuckleRegions.push_back(static_cast<int>(r));
  }
  // The thumb is digit 0 by the layout's convention (HandParameters::digits).
  if (nDigits > 0) thumb = 0;

  // Grasp: longest run of opposed thumb–finger pressing.
  double run = 0.0, bestRun = 0.0, runSqueeze = 0.0, bestSqueeze = 0.0;
  int runSamples = 0;
  // Slap: palm contact episodes.
  double episodeStart = -1.0, episodePeak = 0.0, episodeKnuckle = 0.0, slapScore = 0.0;
  double punchPeak = 0.0;

  auto closeEpisode = [&](double endTime) {
    if (episodeStart < 0) return;
    const double duration = endTime - episodeStart + dt;
    if (duration <= p.slapMaxDuration && episodePeak >= p.slapMinPalmForce && episodeKnuckle <= 0.0)
      slapScore = std::max(slapScore, saturate(episodePeak / p.slapForceScale));
    episodeStart = -1.0;
    episodePeak = episodeKnuckle = 0.0;
  };

  for (std::size_t i = 0; i < frames.size(); ++i) {
    const TactileFrame& f = frames[i];
    double anyForce = 0.0;
    for (double v : f.regionForce) anyForce += v;
    if (anyForce > 0.0 && out.firstContactTime < 0.0) out.firstContactTime = f.t;

    const double ts = touchScore(regions, f, p);
    if (ts > out.touchScore) {
      out.touchScore = ts;
      out.bestTouchSample = static_cast<int>(i);
    }

    double knuckle = 0.0;
    for (int r : knuckleRegions) knuckle += f.regionForce[r];
    punchPeak = std::max(punchPeak, knuckle);

    // grasp
    bool opposed = false;
    double squeeze = 0.0;
    if (thumb >= 0) {
      const auto digits = digitContacts(regions, f, nDigits);
      const DigitContact& th = digits[thumb];
      for (int d = 0; d < nDigits; ++d) {
        if (d == thumb) continue;
        const DigitContact& fi = digits[d];
        if (th.force < p.graspMinForce || fi.force < p.graspMinForce) continue;
        const double n1 = norm(th.push), n2 = norm(fi.push);
        if (n1 <= 0 || n2 <= 0) continue;
        if (dot(th.push, fi.push) / (n1 * n2) <= p.graspOppositionCos) {
          opposed = true;
          squeeze = std::max(squeeze, std::min(th.force, fi.force));
        }
      }
    }
    if (opposed) {
      run += (runSamples == 0 ? dt : f.t - frames[i - 1].t);
      runSqueeze += squeeze;
      ++runSamples;
      if (run > bestRun) {
        bestRun = run;
        bestSqueeze = runSqueeze / runSamples;
      }
    } else {
      run = runSqueeze = 0.0;
      runSamples = 0;
    }

    // slap episodes
    const double palmForce = palm >= 0 ? f.regionForce[palm] : 0.0;
    if (palmForce > 0.0) {
      if (episodeStart < 0) episodeStart = f.t;
      episodePeak = std::max(episodePeak, palmForce);
      episodeKnuckle = std::max(episodeKnuckle, knuckle);
    } else {
      closeEpisode(i > 0 ? frames[i - 1].t : f.t);
    }
  }
  closeEpisode(frames.back().t);

  // the grasp score is a function of the reported hold and squeeze alone
  out.graspHold = bestRun;
  out.graspSqueeze = bestSqueeze;
  if (out.graspHold >= p.graspHoldTime)
    out.richScores[0] = 0.5 * saturate(out.graspHold / (2.0 * p.graspHoldTime)) +
                        0.5 * saturate(out.graspSqueeze / p.graspForceScale);
  out.richScores[1] = slapScore;
  if (punchPeak >= p.punchMinForce) out.richScores[2] = saturate(punchPeak / p.punchForceScale);

  const TactileClass rich[3] = {TactileClass::Grasp, TactileClass::Slap, TactileClass::Punch};
  for (int k = 0; k < 3; ++k)
    if (out.richScores[k] > out.score) {
      out.score = out.richScores[k];
      out.winner = rich[k];
    }
  if (out.winner == TactileClass::None && out.firstContactTime >= 0.0) {
    out.winner = TactileClass::Touch;
    out.score = out.touchScore;
  }
  return out;
}

}  // namespace causact
