#include "control/loop_integrator.h"

#include <cmath>
#include <cstdio>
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
    implicit_ = settings.kind == IntegratorKind::CPodes;
    if (implicit_)
      integ_ = std::make_unique<CPodesIntegrator>(system, CPodes::BDF, CPodes::Newton);
    else
      integ_ = std::make_unique<RungeKuttaMersonIntegrator>(system);
    integ_->setAccuracy(settings.accuracy);
    integ_->setMaximumStepSize(settings.maxStep);
    // return to us every so often, so the per-trial step limit can be enforced
    integ_->setInternalStepLimit(1000);
    maxSteps_ = settings.maxSteps;
    maxRhs_ = settings.maxRhsEvaluations;
    runawaySpeed_ = settings.runawaySpeed;
    integ_->setReturnEveryInternalStep(false);
  }
  void initialize(const State& state) override {
    integ_->initialize(state);
    restarts_ = 0;
  }
  AdvanceResult advanceTo(double t) override {
    try {
      while (true) {
        // never let one stepTo() carry the counts far past the per-trial limits (a step
        // takes at least one equations-of-motion evaluation)
        const std::int64_t left = std::min(maxSteps_ - integ_->getNumStepsTaken(),
                                           maxRhs_ - integ_->getNumRealizations());
        integ_->setInternalStepLimit(static_cast<int>(std::max<std::int64_t>(1, std::min<std::int64_t>(1000, left))));
        const auto status = integ_->stepTo(t);
        if (!findRunaway(integ_->getAdvancedState(), runawaySpeed_).empty())
          return failed(std::string(integ_->getMethodName()) + " stopped at the runaway");
        if (integ_->getNumStepsTaken() >= maxSteps_)
          return failed(std::string(integ_->getMethodName()) + " exceeded " + std::to_string(maxSteps_) +
                        " steps");
        if (integ_->getNumRealizations() > maxRhs_)
          return failed(std::string(integ_->getMethodName()) + " exceeded " + std::to_string(maxRhs_) +
                        " equations-of-motion evaluations");
        switch (status) {
          case Integrator::ReachedReportTime:
          case Integrator::ReachedScheduledEvent:
            if (integ_->getTime() >= t) return {AdvanceResult::ReachedTime, ""};
            break;
          case Integrator::ReachedEventTrigger:
            witnessed_ = true;
            return {AdvanceResult::WitnessCrossed, ""};
          case Integrator::EndOfSimulation:
            return failed("integrator ended the simulation");
          default:
            break;  // step limit, time advanced, start of interval: keep going
        }
      }
    } catch (const std::exception& e) {
      return failed(e.what());
    }
  }
  // Simbody keeps no record of non-finite evaluations: the state it ends at tells.
  AdvanceResult failed(std::string message) const {
    AdvanceResult r{AdvanceResult::Failed, std::move(message)};
    const std::string runaway = findRunaway(integ_->getAdvancedState(), runawaySpeed_);
    r.diverged = !runaway.empty();
    if (r.diverged) r.message = runaway + "; " + r.message;
    return r;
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
    ++restarts_;
  }
  // Simbody's statistics run from initialize() to the next one; reinitialize() keeps them.
  IntegratorCounters counters() const override {
    IntegratorCounters c;
    c.steps = integ_->getNumStepsTaken();
    c.rhsEvaluations = integ_->getNumRealizations();
    c.errorTestFailures = integ_->getNumErrorTestFailures();
    if (implicit_) {
      c.newtonIterations = integ_->getNumIterations();
      c.newtonFailures = integ_->getNumConvergenceTestFailures();
    }
    c.restarts = restarts_;
    return c;
  }

 private:
  std::unique_ptr<Integrator> integ_;
  std::int64_t maxSteps_ = 0;
  std::int64_t maxRhs_ = 0;
  double runawaySpeed_ = 0;  ///< [rad/s or m/s] (IntegratorSettings::runawaySpeed)
  bool witnessed_ = false;
  bool implicit_ = false;    ///< CPodes (Newton iterations), not RK-Merson
  std::int64_t restarts_ = 0;
};

}  // namespace

void addWitnessTrigger(MultibodySystem& system, std::shared_ptr<WitnessSlot> slot) {
  system.addEventHandler(new WitnessTrigger(std::move(slot)));
}

std::string findRunaway(const State& s, double speedLimit) {
  // called after every accepted step: text is made only for a runaway
  const auto number = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  const auto when = [&] { return " at t = " + number(s.getTime()) + " s"; };
  const Vector& q = s.getQ();
  for (int i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i])) return "coordinate q[" + std::to_string(i) + "] = " + number(q[i]) + when();
  const Vector& u = s.getU();
  for (int i = 0; i < u.size(); ++i)
    if (!std::isfinite(u[i]) || std::abs(u[i]) > speedLimit)
      return "speed u[" + std::to_string(i) + "] = " + number(u[i]) + " rad/s or m/s (a runaway: above " +
             number(speedLimit) + ")" + when();
  return "";
}

std::unique_ptr<LoopIntegrator> makeLoopIntegrator(const MultibodySystem& system,
                                                   const IntegratorSettings& settings,
                                                   std::shared_ptr<WitnessSlot> slot) {
  if (settings.kind == IntegratorKind::Cvode) return makeCvodeIntegrator(system, settings, slot);
  return std::make_unique<SimbodyLoopIntegrator>(system, settings);
}

}  // namespace causact
