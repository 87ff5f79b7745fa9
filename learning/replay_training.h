// Retraining a network on everything in its replay store, each item at rate × its score
// (paper Appendix: "after each trial, the network is trained on all the logged training items").
#pragma once

#include <random>

#include "learning/cascade.h"
#include "learning/learner_config.h"
#include "learning/mlp.h"
#include "learning/replay_store.h"

namespace causact::learning {

/// `epochs` passes over `store` (input → target), each in a fresh random order from `rng`.
void retrainOnStore(Mlp& net, const ReplayStore& store, double learningRate, int epochs,
                    std::mt19937_64& rng);

/// As above for a cascade: item input = context, item target = the component values;
/// fedJitter as for Cascade::train (drawn from `rng` too, after the epoch's order).
void retrainOnStore(Cascade& cascade, const ReplayStore& store, double learningRate, int epochs,
                    std::mt19937_64& rng, double fedJitter = 0.0);

/// With p's rate and passes (and, for a cascade, p.fedJitter).
inline void retrainOnStore(Mlp& net, const ReplayStore& store, const ReplayParams& p,
                           std::mt19937_64& rng) {
  retrainOnStore(net, store, p.learningRate, p.epochsPerRetrain, rng);
}
inline void retrainOnStore(Cascade& cascade, const ReplayStore& store, const ReplayParams& p,
                           std::mt19937_64& rng) {
  retrainOnStore(cascade, store, p.learningRate, p.epochsPerRetrain, rng, p.fedJitter);
}

/// Counts a planned trial: one more trial, and one more noise step when the noise anneals
/// per trial (AnnealClock::Trial).
inline void countPlannedTrial(const ReplayParams& p, int& trial, int& noiseStep) {
  ++trial;
  if (p.noise.clock == AnnealClock::Trial) ++noiseStep;
}

/// The logging step of Algorithms 1–3: adds `item` to `store`, retrains `net` (an Mlp or a
/// Cascade) on the whole store with p's rate and passes, and takes one more noise step when
/// the noise anneals per logged item (AnnealClock::LoggedItem).
template <class Network>
void logAndRetrain(Network& net, ReplayStore& store, ReplayItem item, const ReplayParams& p,
                   std::mt19937_64& rng, int& noiseStep) {
  store.add(std::move(item));
  retrainOnStore(net, store, p, rng);
  if (p.noise.clock == AnnealClock::LoggedItem) ++noiseStep;
}

/// The logging step for an item from a cross-location probe (location_probe.h): the noise
/// clock does not move; with `inPlace` the item takes the place of the store's oldest item
/// with the same last `classUnits` inputs (its class or event) when the store is full.
template <class Network>
void logProbeAndRetrain(Network& net, ReplayStore& store, ReplayItem item, const ReplayParams& p,
                        bool inPlace, int classUnits, std::mt19937_64& rng) {
  if (inPlace) store.addInPlaceOfAlike(std::move(item), classUnits);
  else store.add(std::move(item));
  retrainOnStore(net, store, p, rng);
}

}  // namespace causact::learning
