// The store of logged training items (paper Appendix, Algorithms 1–3): the paper's FIFO of the
// most recent ones, or a store balanced over groups of items.
#pragma once

#include <cstddef>
#include <deque>
#include <random>
#include <vector>

#include <Eigen/Dense>

namespace causact::learning {

/// One logged training item.
struct ReplayItem {
  Eigen::VectorXd input;   ///< network input (or context)
  Eigen::VectorXd target;  ///< network target (or target components)
  double score = 0;        ///< reward score; scales the item's learning rate
  /// The stratum a balanced store keeps its share of (simple and causative stages: seen
  /// location index × classes + class or event index); a plain FIFO ignores it.
  int group = 0;
  /// Seen locations at which the item's Δ and class recurred in its sweep (ProbeParams::sweep);
  /// 0: not swept.
  int coverage = 0;
  /// Factor on the score in retraining; 1 unless a sweep weighed the item by its coverage.
  double weight = 1.0;

  bool operator==(const ReplayItem& o) const {
    return score == o.score && group == o.group && coverage == o.coverage &&
           weight == o.weight && input.size() == o.input.size() &&
           target.size() == o.target.size() && input == o.input && target == o.target;
  }
};

/// The group of an item logged at seen location `seenIndex` for class or event `kind`, one of
/// `kinds` (simple and causative stages: 3).
inline int makeStoreGroup(std::size_t seenIndex, int kind, int kinds = 3) {
  return static_cast<int>(seenIndex) * kinds + kind;
}

/// Keeps `capacity` logged items (paper: 200). A plain store is the paper's FIFO: the oldest
/// item is dropped first. A balanced one, when full, drops the oldest item of the largest
/// group (ReplayItem::group; of groups equally large, the one whose oldest item is oldest),
/// so a rare group (a class seldom found at one location) keeps its items until it holds as
/// many as the others. Iteration is in insertion order, oldest first.
class ReplayStore {
 public:
  using const_iterator = std::deque<ReplayItem>::const_iterator;

  /// @throws std::invalid_argument if capacity is 0.
  explicit ReplayStore(std::size_t capacity = 200, bool balanced = false);

  /// Appends `item`; when full, drops the oldest item (balanced: of the largest group).
  void add(ReplayItem item);
  /// Appends `item`; when full, drops the oldest item whose input ends with the same
  /// `tailSize` values as item's (e.g. the same one-hot class), or the oldest item when
  /// none does, so a full store keeps its mix of classes. A balanced store adds `item` as
  /// add() does: its groups keep the mix already, and a same-class victim from another
  /// location could be the last item of a rare group.
  void addInPlaceOfAlike(ReplayItem item, int tailSize);
  /// Calls change(item) on every item, oldest first.
  template <class Change>
  void updateItems(Change change) {
    for (ReplayItem& item : items_) change(item);
  }
  void clear() { items_.clear(); }
  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  std::size_t capacity() const { return capacity_; }
  bool isBalanced() const { return balanced_; }
  /// i-th item, 0 = oldest. @throws std::out_of_range.
  const ReplayItem& at(std::size_t i) const { return items_.at(i); }
  const_iterator begin() const { return items_.begin(); }
  const_iterator end() const { return items_.end(); }

  bool operator==(const ReplayStore& o) const {
    return capacity_ == o.capacity_ && balanced_ == o.balanced_ && items_ == o.items_;
  }

 private:
  std::size_t capacity_;
  bool balanced_ = false;
  std::deque<ReplayItem> items_;
};

/// A random permutation of 0..n−1 (Fisher–Yates over drawIndex): the order of one replay epoch.
std::vector<std::size_t> drawEpochOrder(std::size_t n, std::mt19937_64& rng);

}  // namespace causact::learning
