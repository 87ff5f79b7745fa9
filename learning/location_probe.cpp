#include "learning/location_probe.h"

#include <stdexcept>
#include <string>

#include "learning/random_draws.h"

namespace causact::learning {

TrialStart startTrial(std::deque<LocationProbe>& probes, std::size_t seenCount,
                      std::mt19937_64& rng) {
  TrialStart start;
  if (probes.empty()) {
    start.seenIndex = drawIndex(rng, seenCount);
    return start;
  }
  const LocationProbe& next = probes.front();
  if (next.location >= seenCount || next.tried.size() != seenCount)
    throw std::invalid_argument("a waiting probe does not fit the " + std::to_string(seenCount) +
                                " seen locations (location " + std::to_string(next.location) +
                                ", " + std::to_string(next.tried.size()) + " tried flags)");
  start.probe = std::move(probes.front());
  probes.pop_front();
  start.seenIndex = start.probe->location;
  return start;
}

namespace {

/// `next`, its tried flags copied from `from` or, for a first probe, set at `seenIndex` of
/// `seenCount` alone, placed at an untried seen location drawn uniformly from `rng`; none
/// when every one was tried. `who` names the caller in the error.
std::optional<LocationProbe> placeAtUntried(LocationProbe next,
                                            const std::optional<LocationProbe>& from,
                                            std::size_t seenIndex, std::size_t seenCount,
                                            int request, std::vector<double> perturbation,
                                            std::mt19937_64& rng, const char* who) {
  if (from) {
    next.tried = from->tried;
  } else {
    if (seenIndex >= seenCount)
      throw std::invalid_argument(std::string(who) + ": location index out of range");
    next.tried.assign(seenCount, false);
    next.tried[seenIndex] = true;
  }
  std::vector<std::size_t> untried;
  for (std::size_t i = 0; i < next.tried.size(); ++i)
    if (!next.tried[i]) untried.push_back(i);
  if (untried.empty()) return std::nullopt;
  next.location = untried[drawIndex(rng, untried.size())];
  next.tried[next.location] = true;
  next.request = request;
  next.perturbation = std::move(perturbation);
  return next;
}

}  // namespace

std::optional<LocationProbe> makeFollowUpProbe(const std::optional<LocationProbe>& from,
                                               std::size_t seenIndex, std::size_t seenCount,
                                               int chain, int request,
                                               std::vector<double> perturbation,
                                               std::mt19937_64& rng) {
  if (chain <= 0) return std::nullopt;
  if (from && from->chainLeft <= 0) return std::nullopt;
  LocationProbe next;
  next.chainLeft = from ? from->chainLeft - 1 : chain - 1;
  return placeAtUntried(std::move(next), from, seenIndex, seenCount, request,
                        std::move(perturbation), rng, "makeFollowUpProbe");
}

std::optional<LocationProbe> makeSweepProbe(const std::optional<LocationProbe>& from,
                                            std::size_t seenIndex, std::size_t seenCount,
                                            int request, std::vector<double> perturbation,
                                            int recurred, std::mt19937_64& rng) {
  LocationProbe next;
  next.sweep = true;
  next.recurred = recurred;
  return placeAtUntried(std::move(next), from, seenIndex, seenCount, request,
                        std::move(perturbation), rng, "makeSweepProbe");
}

LocationProbe makeConfirmProbe(std::size_t seenIndex, std::size_t seenCount, int chain,
                               int request, std::vector<double> perturbation,
                               std::vector<double> goal, double score) {
  if (seenIndex >= seenCount)
    throw std::invalid_argument("makeConfirmProbe: location index out of range");
  LocationProbe p;
  p.location = seenIndex;
  p.request = request;
  p.perturbation = std::move(perturbation);
  p.tried.assign(seenCount, false);
  p.tried[seenIndex] = true;
  p.chainLeft = chain;
  p.pendingGoal = std::move(goal);
  p.pendingScore = score;
  return p;
}

}  // namespace causact::learning
