// The plan activation network: object category → planned sequence of two actions
// (paper §2.3.3 and Algorithm 3).
#pragma once

#include <array>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "learning/mlp.h"
#include "learning/stage_world.h"

namespace causact::learning {

/// Units of one step of the action-planning system, in the paper's order.
enum class PlanUnit { Squash, Bend, Open, Cause };
inline constexpr int kPlanUnitCount = 4;
inline constexpr int kPlanSteps = 2;  ///< the paper's plans are pairs [P1, P2]

PlanUnit toPlanUnit(CausativeAction a);
const char* getName(PlanUnit u);

/// A planned sequence, held as a whole (both steps active in parallel, paper §2.3.3).
struct ActionPlan {
  std::array<PlanUnit, kPlanSteps> steps{};  ///< winner of each step
  Eigen::VectorXd activity;                  ///< raw output (kPlanSteps × kPlanUnitCount)
  /// The caused action the plan aims at: the most active caused-action unit of the
  /// last step ("cause" excluded) — what feeds the causative network's planning input.
  CausativeAction getPlannedAction() const;
};

/// Parameters of the plan activation network.
struct PlanActivationParams {
  std::vector<std::string> categories{"lever", "door", "plates"};  ///< one-hot input order
  int hidden = 6;           ///< logistic hidden units
  double initRange = 0.5;   ///< initial weights uniform in ±initRange
};

/// MLP from a one-hot object category to 2 × 4 logistic plan units; learns
/// c → [cause, a] whenever event a occurs on an object of category c.
class PlanActivationNetwork {
 public:
  PlanActivationNetwork() = default;
  /// @throws std::invalid_argument on no or duplicate categories.
  PlanActivationNetwork(const PlanActivationParams& params, std::mt19937_64& rng);
  /// From saved parts. @throws std::invalid_argument if `net` does not fit.
  PlanActivationNetwork(std::vector<std::string> categories, Mlp net);

  const std::vector<std::string>& getCategories() const { return categories_; }
  const Mlp& getNetwork() const { return net_; }
  /// Index of `category`. @throws std::invalid_argument naming it and the valid ones.
  int getCategoryIndex(const std::string& category) const;
  /// One-hot input of `category`.
  Eigen::VectorXd makeInput(const std::string& category) const;
  /// Target [cause, a] (kPlanSteps × kPlanUnitCount).
  static Eigen::VectorXd makeTarget(CausativeAction a);

  ActionPlan calcPlan(const std::string& category) const;
  /// `steps` SGD steps towards [cause, a] for `category`; returns the final error.
  double learn(const std::string& category, CausativeAction a, double learningRate,
               double score = 1.0, int steps = 1);

  bool operator==(const PlanActivationNetwork& o) const {
    return categories_ == o.categories_ && net_ == o.net_;
  }

 private:
  std::vector<std::string> categories_;
  Mlp net_;
};

}  // namespace causact::learning
