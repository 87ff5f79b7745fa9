// Exploration-noise annealing and the rising logging threshold (paper Appendix, Algorithms 1–3).
#pragma once

#include <algorithm>
#include <cmath>

namespace causact::learning {

/// How the exploration noise falls from its initial value to zero.
enum class AnnealShape {
  Linear,       ///< a(s) = a0 · (1 − s/S)
  Exponential,  ///< a(s) = a0 · (e^{−k s/S} − e^{−k}) / (1 − e^{−k}): fast early, exactly 0 at S
};

/// What advances the noise schedule's step counter.
enum class AnnealClock {
  Trial,       ///< every trial (so the noise reaches zero at a known trial)
  LoggedItem,  ///< every logged item, as in Algorithms 1–3 ("maximum possible random noise reduced")
};

/// Maximum exploration noise a(s) after s steps; zero from `annealSteps` on.
///
/// The noise is a uniform draw in [−a, a]·(range of the value), added to the network's
/// output (goal joint angles or perturbation components) and reflected into the range.
struct NoiseSchedule {
  /// a0, as a fraction of the value's range [1]; 1 ≈ uniform over the range
  /// (choice measured: docs/experiments.md, "simple initial noise 2.0").
  double initial = 1.0;
  int annealSteps = 300;  ///< S: steps until the noise is zero
  AnnealShape shape = AnnealShape::Linear;
  double sharpness = 3.0; ///< k of the exponential shape [1]
  AnnealClock clock = AnnealClock::Trial;

  double calcAmplitude(int step) const {
    if (annealSteps <= 0 || step >= annealSteps) return 0.0;
    const double f = std::max(0, step) / static_cast<double>(annealSteps);
    if (shape == AnnealShape::Linear) return initial * (1.0 - f);
    const double ek = std::exp(-sharpness);
    return initial * (std::exp(-sharpness * f) - ek) / (1.0 - ek);
  }
};

/// Minimum score for a trial to be logged, rising linearly during learning (Appendix:
/// "a minimum threshold score ... which is increased as learning proceeds").
///
/// m(t) = initial + (final − initial) · min(1, t/riseTrials), t = trials so far.
struct ThresholdSchedule {
  double initial = 0.0;  ///< threshold at the first trial [score units, 0–1]
  double final = 0.3;    ///< threshold from `riseTrials` on [score units, 0–1]
  int riseTrials = 300;  ///< trials over which it rises

  double calcThreshold(int trial) const {
    if (riseTrials <= 0) return final;
    const double f = std::clamp(trial / static_cast<double>(riseTrials), 0.0, 1.0);
    return initial + (final - initial) * f;
  }
};

}  // namespace causact::learning
