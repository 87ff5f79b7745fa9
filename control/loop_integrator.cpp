#include "control/loop_integrator.h"

#include <stdexcept>

namespace causact {

using namespace SimTK;

const char* toString(IntegratorKind k) {
  switch (k) {
    case IntegratorKind::Cvode: return "cvode";
    case IntegratorKind::CPodes: return "cpodes";
    case IntegratorKind::RKMerson: return "rkmerson";
  }
  return "?";
}

IntegratorKind parseIntegratorKind(const std::string& s) {
  for (IntegratorKind k : {IntegratorKind::Cvode, IntegratorKind::CPodes, IntegratorKind::RKMerson})
    if (s == toString(k)) return k;
  throw std::invalid_argument("unknown integrator '" + s + "' (expected cvode, cpodes or rkmerson)");
}

namespace {

/// Simbody event trigger whose witness is the slot's function.
class WitnessTrigger : public TriggeredEventHandler {
 public:
  explicit WitnessTrigger(std::shared_ptr<WitnessSlot> slot)
      : TriggeredEventHandler(Stage::Position), slot_(std::move(slot)) {
    getTriggerInfo().setTriggerOnRisingSignTransition(false);
    getTriggerInfo().setTriggerOnFallingSignTransition(true);
  }
  Real getValue(const State& state) const override { return slot_->value(state); }
  void handleEvent(State&, Real, bool&) const override {}  // the caller handles it

 private:
  std::shared_ptr<WitnessSlot> slot_;
};

/// Simbody's CPodes or Runge–Kutta–Merson behind the LoopIntegrator interface.
class SimbodyLoopIntegrator : public LoopIntegrator {
 public:
  SimbodyLoopIntegrator(const MultibodySystem& system, const IntegratorSettings& settings) {
    if (settings.kind == IntegratorKind::CPodes)
      integ_ = std::make_unique<CPodesIntegrator>(system, CPodes::BDF, CPodes::Newton);
    else
      integ_ = std::make_unique<RungeKuttaMersonIntegrator>(system);
    integ_->setAccuracy(settings.accuracy);
    integ_->setMaximumStepSize(settings.maxStep);
    // return to us every so often, so the per-trial step limit can be enforced
    integ_->setInternalStepLimit(1000);
    maxSteps_ = settings.maxSteps;
    maxRhs_ = settings.maxRhsEvaluations;
    integ_->setReturnEveryInternalStep(false);
  }
  void initialize(const State& state) override { integ_->initialize(state); }
  AdvanceResult advanceTo(double t) override {
    try {
      while (true) {
        // never let one stepTo() carry the counts far past the per-trial limits (a step
        // takes at least one equations-of-motion evaluation)
        const std::int64_t left = std::min(maxSteps_ - integ_->getNumStepsTaken(),
                                           maxRhs_ - integ_->getNumRealizations());
        integ_->setInternalStepLimit(static_cast<int>(std::max<std::int64_t>(1, std::min<std::int64_t>(1000, left))));
        const auto status = integ_->stepTo(t);
        if (integ_->getNumStepsTaken() >= maxSteps_)
          return {AdvanceResult::Failed,
                  std::string(integ_->getMethodName()) + " exceeded " + std::to_string(maxSteps_) + " steps"};
        if (integ_->getNumRealizations() > maxRhs_)
          return {AdvanceResult::Failed, std::string(integ_->getMethodName()) + " exceeded " +
                                             std::to_string(maxRhs_) + " equations-of-motion evaluations"};
        switch (status) {
          case Integrator::ReachedReportTime:
          case Integrator::ReachedScheduledEvent:
            if (integ_->getTime() >= t) return {AdvanceResult::ReachedTime, ""};
            break;
          case Integrator::ReachedEventTrigger:
            witnessed_ = true;
            return {AdvanceResult::WitnessCrossed, ""};
          case Integrator::EndOfSimulation:
            return {AdvanceResult::Failed, "integrator ended the simulation"};
          default:
            break;  // step limit, time advanced, start of interval: keep going
        }
      }
    } catch (const std::exception& e) {
      return {AdvanceResult::Failed, e.what()};
    }
  }
  // After an event the advanced state (just past the crossing) is the one to
  // change; otherwise the (possibly interpolated) current state.
  const State& state() const override {
    return witnessed_ ? integ_->getAdvancedState() : integ_->getState();
  }
  State& updState() override { return integ_->updAdvancedState(); }
  void reinitialize() override {
    integ_->reinitialize(Stage::Position, false);
    witnessed_ = false;
  }
  std::int64_t stepCount() const override { return integ_->getNumStepsTaken(); }
  std::int64_t rhsCount() const override { return integ_->getNumRealizations(); }

 private:
  std::unique_ptr<Integrator> integ_;
  std::int64_t maxSteps_ = 0;
  std::int64_t maxRhs_ = 0;
  bool witnessed_ = false;
};

}  // namespace

void addWitnessTrigger(MultibodySystem& system, std::shared_ptr<WitnessSlot> slot) {
  system.addEventHandler(new WitnessTrigger(std::move(slot)));
}

std::unique_ptr<LoopIntegrator> makeLoopIntegrator(const MultibodySystem& system,
                                                   const IntegratorSettings& settings,
                                                   std::shared_ptr<WitnessSlot> slot) {
  if (settings.kind == IntegratorKind::Cvode) return makeCvodeIntegrator(system, settings, slot);
  return std::make_unique<SimbodyLoopIntegrator>(system, settings);
}

}  // namespace causact
