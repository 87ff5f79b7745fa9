#include "learning/plan_activation.h"

#include <algorithm>
#include <stdexcept>

namespace causact::learning {

PlanUnit toPlanUnit(CausativeAction a) { return static_cast<PlanUnit>(static_cast<int>(a)); }

const char* getName(PlanUnit u) {
  switch (u) {
    case PlanUnit::Squash: return "squash";
    case PlanUnit::Bend: return "bend";
    case PlanUnit::Open: return "open";
    case PlanUnit::Cause: return "cause";
  }
  return "?";
}

CausativeAction ActionPlan::getPlannedAction() const {
  const int base = (kPlanSteps - 1) * kPlanUnitCount;
  int best = 0;
  for (int i = 1; i < 3; ++i)
    if (activity.size() >= base + 3 && activity[base + i] > activity[base + best]) best = i;
  return static_cast<CausativeAction>(best);
}

PlanActivationNetwork::PlanActivationNetwork(const PlanActivationParams& params,
                                             std::mt19937_64& rng)
    : categories_(params.categories) {
  if (categories_.empty()) throw std::invalid_argument("PlanActivationNetwork: no categories");
  for (size_t i = 0; i < categories_.size(); ++i)
    if (std::count(categories_.begin(), categories_.end(), categories_[i]) > 1)
      throw std::invalid_argument("PlanActivationNetwork: duplicate category '" + categories_[i] + "'");
  net_ = Mlp({static_cast<int>(categories_.size()), params.hidden, kPlanSteps * kPlanUnitCount,
              OutputActivation::Sigmoid},
             rng, params.initRange);
}

PlanActivationNetwork::PlanActivationNetwork(std::vector<std::string> categories, Mlp net)
    : categories_(std::move(categories)), net_(std::move(net)) {
  const MlpShape s = net_.getShape();
  if (categories_.empty() || s.inputs != static_cast<int>(categories_.size()) ||
      s.outputs != kPlanSteps * kPlanUnitCount)
    throw std::invalid_argument("PlanActivationNetwork: network does not fit the categories");
}

int PlanActivationNetwork::getCategoryIndex(const std::string& category) const {
  for (size_t i = 0; i < categories_.size(); ++i)
    if (categories_[i] == category) return static_cast<int>(i);
  std::string valid;
  for (const auto& c : categories_) valid += (valid.empty() ? "" : ", ") + c;
  throw std::invalid_argument("PlanActivationNetwork: unknown object category '" + category +
                              "' (valid: " + valid + ")");
}

Eigen::VectorXd PlanActivationNetwork::makeInput(const std::string& category) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(categories_.size()));
  x[getCategoryIndex(category)] = 1.0;
  return x;
}

Eigen::VectorXd PlanActivationNetwork::makeTarget(CausativeAction a) {
  Eigen::VectorXd t = Eigen::VectorXd::Zero(kPlanSteps * kPlanUnitCount);
  t[static_cast<int>(PlanUnit::Cause)] = 1.0;
  t[kPlanUnitCount + static_cast<int>(toPlanUnit(a))] = 1.0;
  return t;
}

ActionPlan PlanActivationNetwork::calcPlan(const std::string& category) const {
  ActionPlan p;
  p.activity = net_.calcOutput(makeInput(category));
  for (int s = 0; s < kPlanSteps; ++s) {
    int best = 0;
    for (int i = 1; i < kPlanUnitCount; ++i)
      if (p.activity[s * kPlanUnitCount + i] > p.activity[s * kPlanUnitCount + best]) best = i;
    p.steps[s] = static_cast<PlanUnit>(best);
  }
  return p;
}

double PlanActivationNetwork::learn(const std::string& category, CausativeAction a,
                                    double learningRate, double score, int steps) {
  const Eigen::VectorXd x = makeInput(category), t = makeTarget(a);
  for (int i = 0; i < steps; ++i) net_.train(x, t, learningRate, score);
  return net_.calcError(x, t);
}

}  // namespace causact::learning
