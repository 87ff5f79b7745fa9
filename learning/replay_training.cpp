#include "learning/replay_training.h"

#include <vector>

namespace causact::learning {

void retrainOnStore(Mlp& net, const ReplayStore& store, double learningRate, int epochs,
                    std::mt19937_64& rng) {
  for (int e = 0; e < epochs; ++e)
    for (std::size_t i : drawEpochOrder(store.size(), rng)) {
      const ReplayItem& item = store.at(i);
      net.train(item.input, item.target, learningRate, item.score * item.weight);
    }
}

void retrainOnStore(Cascade& cascade, const ReplayStore& store, double learningRate, int epochs,
                    std::mt19937_64& rng, double fedJitter) {
  for (int e = 0; e < epochs; ++e)
    for (std::size_t i : drawEpochOrder(store.size(), rng)) {
      const ReplayItem& item = store.at(i);
      const std::vector<double> t(item.target.data(), item.target.data() + item.target.size());
      cascade.train(item.input, t, learningRate, item.score * item.weight, fedJitter, &rng);
    }
}

}  // namespace causact::learning
