// Retraining a network on everything in its replay store, each item at rate × its score
// (paper Appendix: "after each trial, the network is trained on all the logged training items").
#pragma once

#include <random>

#include "learning/cascade.h"
#include "learning/mlp.h"
#include "learning/replay_store.h"

namespace causact::learning {

/// `epochs` passes over `store` (input → target), each in a fresh random order from `rng`.
void retrainOnStore(Mlp& net, const ReplayStore& store, double learningRate, int epochs,
                    std::mt19937_64& rng);

/// As above for a cascade: item input = context, item target = the component values.
void retrainOnStore(Cascade& cascade, const ReplayStore& store, double learningRate, int epochs,
                    std::mt19937_64& rng);

}  // namespace causact::learning
