#include "learning/replay_store.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "learning/random_draws.h"

namespace causact::learning {

ReplayStore::ReplayStore(std::size_t capacity, bool balanced)
    : capacity_(capacity), balanced_(balanced) {
  if (capacity_ == 0) throw std::invalid_argument("ReplayStore: capacity must be at least 1");
}

void ReplayStore::add(ReplayItem item) {
  if (items_.size() == capacity_) {
    if (balanced_) {
      std::map<int, std::size_t> counts;
      std::size_t largest = 0;
      for (const ReplayItem& it : items_) largest = std::max(largest, ++counts[it.group]);
      // the first (oldest) item of a largest group: of equal groups, the oldest item's
      items_.erase(std::find_if(items_.begin(), items_.end(), [&](const ReplayItem& it) {
        return counts[it.group] == largest;
      }));
    } else {
      items_.pop_front();
    }
  }
  items_.push_back(std::move(item));
}

void ReplayStore::addInPlaceOfAlike(ReplayItem item, int tailSize) {
  if (balanced_) return add(std::move(item));  // the groups already keep the mix
  if (items_.size() == capacity_) {
    auto victim = items_.begin();
    for (auto it = items_.begin(); it != items_.end(); ++it)
      if (it->input.size() == item.input.size() && tailSize <= item.input.size() &&
          it->input.tail(tailSize) == item.input.tail(tailSize)) {
        victim = it;
        break;
      }
    items_.erase(victim);
  }
  items_.push_back(std::move(item));
}

std::vector<std::size_t> drawEpochOrder(std::size_t n, std::mt19937_64& rng) {
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  for (std::size_t i = n; i > 1; --i) std::swap(order[i - 1], order[drawIndex(rng, i)]);
  return order;
}

}  // namespace causact::learning
