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

std::optional<LocationProbe> makeFollowUpProbe(const std::optional<LocationProbe>& from,
                                               std::size_t seenIndex, std::size_t seenCount,
                                               int chain, int request,
                                               std::vector<double> perturbation,
                                               std::mt19937_64& rng) {
  if (chain <= 0) return std::nullopt;
  LocationProbe next;
  if (from) {
    if (from->chainLeft <= 0) return std::nullopt;
    next.tried = from->tried;
    next.chainLeft = from->chainLeft - 1;
  } else {
    if (seenIndex >= seenCount)
      throw std::invalid_argument("makeFollowUpProbe: location index out of range");
    next.tried.assign(seenCount, false);
    next.tried[seenIndex] = true;
    next.chainLeft = chain - 1;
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

std::optional<LocationProbe> makeSweepProbe(const std::optional<LocationProbe>& from,
                                            std::size_t seenIndex, std::size_t seenCount,
                                            int request, std::vector<double> perturbation,
                                            int recurred, std::mt19937_64& rng) {
  LocationProbe next;
  if (from) {
    next.tried = from->tried;
  } else {
    if (seenIndex >= seenCount)
      throw std::invalid_argument("makeSweepProbe: location index out of range");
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
  next.sweep = true;
  next.recurred = recurred;
  return next;
}

}  // namespace causact::learning
