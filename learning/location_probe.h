// Cross-location probes: a logged perturbation tried again, without noise, at another seen
// location (an extension of the paper's Algorithms 2 and 3; SimpleConfig::probeChain).
//
// A perturbation that produces its class at several seen locations tends to produce it at
// the locations between them as well (docs/experiments.md, "Transfer of a Δ's class between
// locations"), but exploration at one location at a time rarely finds the same perturbation
// twice. A probe asks the world
// whether the perturbation just logged at one seen location also works at another, so
// that such perturbations are logged at each location where they work.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <random>
#include <vector>

namespace causact::learning {

/// A logged perturbation waiting to be tried at a seen location.
struct LocationProbe {
  std::size_t location = 0;        ///< index into the seen locations
  int request = 0;                 ///< the class (simple) or object (causative) index to ask for
  std::vector<double> perturbation;///< Δ (3) or Δ1, Δ2 (6) [rad]
  std::vector<bool> tried;         ///< seen locations it was logged at or tried, by index
  int chainLeft = 0;               ///< follow-up probes it may still have
  /// Part of a sweep (makeSweepProbe): it goes on to every seen location, whatever happens.
  bool sweep = false;
  /// Sweep: the seen locations where the class recurred so far, the logged one included.
  int recurred = 0;
  /// Confirmation (makeConfirmProbe): the goal [rad] and score of the explored trial whose
  /// item waits to be logged; empty for any other probe.
  std::vector<double> pendingGoal;
  double pendingScore = 0.0;

  bool operator==(const LocationProbe& o) const {
    return location == o.location && request == o.request && perturbation == o.perturbation &&
           tried == o.tried && chainLeft == o.chainLeft && sweep == o.sweep &&
           recurred == o.recurred && pendingGoal == o.pendingGoal &&
           pendingScore == o.pendingScore;
  }
};

/// Where a stage's next trial starts: the first waiting probe (taken off `probes`), or,
/// when none waits, a seen location drawn uniformly from `rng`.
struct TrialStart {
  std::optional<LocationProbe> probe;
  std::size_t seenIndex = 0;  ///< index into the seen locations
};
/// @throws std::invalid_argument, leaving `probes` as it was, if the first probe's location
///   is not below `seenCount` or it does not have `seenCount` tried flags.
TrialStart startTrial(std::deque<LocationProbe>& probes, std::size_t seenCount,
                      std::mt19937_64& rng);

/// The probe that follows a logged item, or none: `from` is the probe the item came from
/// (none for an explored item at seen location `seenIndex` of `seenCount`); `chain` is the
/// number of probes an explored item may lead to. The next location is drawn uniformly from
/// `rng` among those not yet tried; none when the chain is spent or every one was tried.
std::optional<LocationProbe> makeFollowUpProbe(const std::optional<LocationProbe>& from,
                                               std::size_t seenIndex, std::size_t seenCount,
                                               int chain, int request,
                                               std::vector<double> perturbation,
                                               std::mt19937_64& rng);

/// The next probe of a sweep, or none when every seen location has been tried: `from` is the
/// sweep probe just run (none for the explored item that starts a sweep at seen location
/// `seenIndex` of `seenCount`), `recurred` the seen locations where the class recurred so
/// far (1 when a sweep starts). Unlike a chain, a sweep goes on after a miss, so each swept
/// Δ is tried at every seen location. The next location is drawn uniformly from `rng` among
/// those not yet tried.
std::optional<LocationProbe> makeSweepProbe(const std::optional<LocationProbe>& from,
                                            std::size_t seenIndex, std::size_t seenCount,
                                            int request, std::vector<double> perturbation,
                                            int recurred, std::mt19937_64& rng);

/// The confirmation of an explored item (ProbeParams::confirm): its Δ tried again at the
/// same seen location `seenIndex` of `seenCount`, holding the explored trial's goal and score
/// until it is confirmed. Its tried flags are the location's alone, and its chain is
/// `chain`, so that a confirmed item's follow-ups are an explored item's.
LocationProbe makeConfirmProbe(std::size_t seenIndex, std::size_t seenCount, int chain,
                               int request, std::vector<double> perturbation,
                               std::vector<double> goal, double score);

}  // namespace causact::learning
