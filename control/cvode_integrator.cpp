// SUNDIALS CVODE over Simbody's equations of motion: the project's production
// integrator. Simbody is the right-hand side: Y = [q; u; z], ẏ from
// realize(Acceleration). This is the only translation unit that sees CVODE.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "control/loop_integrator.h"

namespace causact {

using namespace SimTK;

namespace {

/// CVODE's name for a return flag. CVodeGetReturnFlagName returns a malloc'd copy, which the
/// caller frees.
std::string returnFlagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string out = name ? name : "unknown flag " + std::to_string(flag);
  std::free(name);
  return out;
}

class CvodeLoopIntegrator : public LoopIntegrator {
 public:
  CvodeLoopIntegrator(const MultibodySystem& system, const IntegratorSettings& settings,
                      std::shared_ptr<WitnessSlot> slot)
      : system_(system), settings_(settings), slot_(std::move(slot)) {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("SUNContext_Create failed");
  }
  ~CvodeLoopIntegrator() override {
    release();
    SUNContext_Free(&ctx_);
  }

  void initialize(const State& state) override {
    release();
    steps_ = rhsCalls_ = 0;
    banked_ = IntegratorCounters{};
    pendingRoot_ = false;
    state_ = state;
    system_.realize(state_, Stage::Acceleration);
    current_ = state_;
    n_ = state_.getNY();
    y_ = N_VNew_Serial(n_, ctx_);
    yInterp_ = N_VNew_Serial(n_, ctx_);
    fromState(state_, y_);
    mem_ = CVodeCreate(CV_BDF, ctx_);
    check(CVodeInit(mem_, &CvodeLoopIntegrator::rhs, state_.getTime(), y_), "CVodeInit");
    check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
    // CVODE's messages go into the failure message instead of stderr
    check(CVodeSetErrHandlerFn(mem_, &CvodeLoopIntegrator::keepError, this), "CVodeSetErrHandlerFn");
    check(CVodeSStolerances(mem_, settings_.accuracy, settings_.accuracy * settings_.absoluteScale),
          "CVodeSStolerances");
    A_ = SUNDenseMatrix(n_, n_, ctx_);
    LS_ = SUNLinSol_Dense(y_, A_, ctx_);
    if (!A_ || !LS_) throw std::runtime_error("CVODE dense linear solver could not be created");
    check(CVodeSetLinearSolver(mem_, LS_, A_), "CVodeSetLinearSolver");
    check(CVodeSetMaxNumSteps(mem_, 20000), "CVodeSetMaxNumSteps");
    check(CVodeSetMaxStep(mem_, settings_.maxStep), "CVodeSetMaxStep");
    // A diverging trial shrinks the step toward zero instead of failing: give
    // up below a step no physical event here needs.
    check(CVodeSetMinStep(mem_, settings_.minStep), "CVodeSetMinStep");
    check(CVodeRootInit(mem_, 1, &CvodeLoopIntegrator::root), "CVodeRootInit");
    int direction = -1;  // positive to non-positive only
    check(CVodeSetRootDirection(mem_, &direction), "CVodeSetRootDirection");
    check(CVodeSetNoInactiveRootWarn(mem_), "CVodeSetNoInactiveRootWarn");
    t_ = state_.getTime();
  }

  AdvanceResult advanceTo(double tOut) override {
    // A crossing found inside a step that ended beyond an earlier output time.
    if (pendingRoot_) {
      if (rootState_.getTime() <= tOut) {
        pendingRoot_ = false;
        current_ = rootState_;
        return {AdvanceResult::WitnessCrossed, ""};
      }
      interpolate(tOut);
      return {AdvanceResult::ReachedTime, ""};
    }
    if (tOut <= t_) {
      interpolate(tOut);
      return {AdvanceResult::ReachedTime, ""};
    }
    nonFinite_ = false;
    while (t_ < tOut) {
      if (steps_ >= settings_.maxSteps)
        return failed("CVODE exceeded " + std::to_string(settings_.maxSteps) + " steps" + statistics());
      realtype tReached = t_;
      const int flag = CVode(mem_, tOut, y_, &tReached, CV_ONE_STEP);
      if (flag < 0 && rhsCalls_ > settings_.maxRhsEvaluations)  // rhs refused to go on
        return failed("CVODE exceeded " + std::to_string(settings_.maxRhsEvaluations) +
                      " equations-of-motion evaluations" + statistics());
      if (flag < 0)
        return failed(std::string("CVODE: ") + returnFlagName(flag) +
                      (lastError_.empty() ? "" : ": " + lastError_) + statistics());
      ++steps_;
      t_ = tReached;
      // Keep the integrator's state at the accepted step and let Simbody's
      // auto-update discrete variables (the contact tracker's memory) advance. The
      // tracker's active contacts are its only update computed below Acceleration, and they
      // depend on the positions alone: realizing Position computes exactly what Dynamics
      // would have for them, at a fraction of the cost.
      toState(y_, t_, state_);
      if (!findRunaway(state_, settings_.runawaySpeed).empty())
        return failed("CVODE stopped at the runaway" + statistics());
      system_.realize(state_, Stage::Position);
      state_.autoUpdateDiscreteVariables();
      if (flag == CV_ROOT_RETURN) {
        rootState_ = state_;
        if (t_ <= tOut) {
          current_ = rootState_;
          return {AdvanceResult::WitnessCrossed, ""};
        }
        pendingRoot_ = true;  // report tOut first, the crossing on the next call
        interpolate(tOut);
        return {AdvanceResult::ReachedTime, ""};
      }
    }
    interpolate(tOut);
    return {AdvanceResult::ReachedTime, ""};
  }

  const State& state() const override { return current_; }
  State& updState() override { return current_; }

  void reinitialize() override {
    // the caller changed discrete variables of current_: restart from it
    state_ = current_;
    system_.realize(state_, Stage::Acceleration);
    fromState(state_, y_);
    t_ = state_.getTime();
    pendingRoot_ = false;
    banked_ = cvodeCounters();  // CVodeReInit sets CVODE's own counters back to zero
    ++banked_.restarts;
    check(CVodeReInit(mem_, t_, y_), "CVodeReInit");
  }

  IntegratorCounters counters() const override {
    IntegratorCounters c = cvodeCounters();
    c.steps = steps_;
    c.rhsEvaluations = rhsCalls_;
    c.restarts = banked_.restarts;
    return c;
  }

 private:
  /// A failed advance: current_ ← the last accepted step (CVode leaves y(t_n) in y_ when it
  /// fails; only Y and t are written, as in interpolate, and nothing is realized: the state
  /// may not be finite). Diverged if that state ran away or if the equations met a
  /// non-finite state or derivative during this advance.
  AdvanceResult failed(std::string message) {
    toState(y_, t_, current_);
    AdvanceResult r{AdvanceResult::Failed, std::move(message)};
    const std::string runaway = findRunaway(current_, settings_.runawaySpeed);
    if (!runaway.empty()) r.message = runaway + "; " + r.message;
    else if (nonFinite_) r.message = "the equations met a non-finite state or derivative; " + r.message;
    r.diverged = !runaway.empty() || nonFinite_;
    return r;
  }

  /// CVODE's own counters, which run from the last (re)initialization (steps: CVODE's count).
  IntegratorCounters sinceRestart() const {
    long steps = 0, jacobianRhs = 0, jacobians = 0, setups = 0, iterations = 0, newtonFails = 0,
         errorFails = 0;
    CVodeGetNumSteps(mem_, &steps);
    CVodeGetNumLinRhsEvals(mem_, &jacobianRhs);
    CVodeGetNumJacEvals(mem_, &jacobians);
    CVodeGetNumLinSolvSetups(mem_, &setups);
    CVodeGetNumNonlinSolvIters(mem_, &iterations);
    CVodeGetNumNonlinSolvConvFails(mem_, &newtonFails);
    CVodeGetNumErrTestFails(mem_, &errorFails);
    IntegratorCounters c;
    c.steps = steps;
    c.jacobianRhsEvaluations = jacobianRhs;
    c.jacobianEvaluations = jacobians;
    c.newtonSetups = setups;
    c.newtonIterations = iterations;
    c.newtonFailures = newtonFails;
    c.errorTestFailures = errorFails;
    return c;
  }

  /// CVODE's counters since the last (re)initialization, added to those banked before it.
  IntegratorCounters cvodeCounters() const {
    IntegratorCounters c = banked_;
    if (!mem_) return c;
    const IntegratorCounters now = sinceRestart();
    const auto add = [](std::int64_t banked, std::int64_t n) { return std::max<std::int64_t>(banked, 0) + n; };
    c.jacobianRhsEvaluations = add(banked_.jacobianRhsEvaluations, now.jacobianRhsEvaluations);
    c.jacobianEvaluations = add(banked_.jacobianEvaluations, now.jacobianEvaluations);
    c.newtonSetups = add(banked_.newtonSetups, now.newtonSetups);
    c.newtonIterations = add(banked_.newtonIterations, now.newtonIterations);
    c.newtonFailures = add(banked_.newtonFailures, now.newtonFailures);
    c.errorTestFailures = banked_.errorTestFailures + now.errorTestFailures;
    return c;
  }

  /// Why a trial stalled: CVODE's counters since the last restart, for the failure message.
  std::string statistics() const {
    const IntegratorCounters c = sinceRestart();
    realtype lastStep = 0;
    CVodeGetLastStep(mem_, &lastStep);
    return " at t = " + std::to_string(t_) + " s (since the last restart: " + std::to_string(c.steps) +
           " steps, " + std::to_string(c.errorTestFailures) + " error-test failures, " +
           std::to_string(c.newtonFailures) + " Newton convergence failures, " +
           std::to_string(c.newtonSetups) + " Newton-matrix setups, " +
           std::to_string(c.jacobianEvaluations) + " Jacobians; last step " +
           [&] { char b[32]; std::snprintf(b, sizeof b, "%.3g", lastStep); return std::string(b); }() + " s)";
  }

  static void keepError(int, const char* module, const char* function, char* msg, void* user) {
    static_cast<CvodeLoopIntegrator*>(user)->lastError_ =
        std::string(module) + " " + function + ": " + msg;
  }

  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<CvodeLoopIntegrator*>(user);
    ++self->rhsCalls_;
    if (self->rhsCalls_ > self->settings_.maxRhsEvaluations) return -1;  // unrecoverable: stop
    try {
      const realtype* yin = N_VGetArrayPointer(y);
      for (int i = 0; i < self->n_; ++i)
        if (!std::isfinite(yin[i])) {  // the state itself diverged: stop
          self->nonFinite_ = true;
          return -1;
        }
      toState(y, t, self->state_);
      self->system_.realize(self->state_, Stage::Acceleration);
      const Vector& yd = self->state_.getYDot();
      realtype* out = N_VGetArrayPointer(ydot);
      for (int i = 0; i < self->n_; ++i) {
        if (!std::isfinite(yd[i])) {  // recoverable: CVODE retries smaller
          self->nonFinite_ = true;
          return 1;
        }
        out[i] = yd[i];
      }
      return 0;
    } catch (const std::exception&) {
      return 1;
    }
  }

  static int root(realtype t, N_Vector y, realtype* g, void* user) {
    auto* self = static_cast<CvodeLoopIntegrator*>(user);
    try {
      // state_ too: CVODE asks for g at the step it has just taken, where the state_ of the
      // step's end (advanceTo) then finds its positions realized. The witness reads the
      // positions only, not the discrete variables.
      State& s = self->state_;
      toState(y, t, s);
      self->system_.realize(s, Stage::Position);
      g[0] = self->slot_ ? self->slot_->value(s) : 1.0;
      return 0;
    } catch (const std::exception&) {
      return -1;
    }
  }

  /// current_ ← the dense-output solution at t (between accepted steps).
  /// Only Y and t are written: current_ shares state_'s discrete variables
  /// (copied at initialize and after each witness), and a full State copy per
  /// sample would cost more than the integration itself. Nothing is realized: the
  /// caller realizes the stage it reads (a trial's sample needs Dynamics, not the
  /// accelerations).
  void interpolate(double t) {
    const int flag = CVodeGetDky(mem_, t, 0, yInterp_);
    toState(flag == CV_SUCCESS ? yInterp_ : y_, flag == CV_SUCCESS ? t : t_, current_);
  }

  /// s ← (t, y), invalidating only the stages whose inputs changed. A difference-quotient
  /// Jacobian column that perturbs one u or z keeps the positions' realized cache (and the
  /// articulated-body inertias), which is most of a realization; what is computed again is
  /// computed from the same bits, so the results are the same as after a full invalidation.
  static void toState(N_Vector y, double t, State& s) {
    const realtype* a = N_VGetArrayPointer(y);
    if (!sameBits(s.getTime(), t)) s.setTime(t);
    const int nq = s.getNQ(), nu = s.getNU();
    if (!sameBits(s.getQ(), a)) copyInto(s.updQ(), a);
    if (!sameBits(s.getU(), a + nq)) copyInto(s.updU(), a + nq);
    if (!sameBits(s.getZ(), a + nq + nu)) copyInto(s.updZ(), a + nq + nu);
  }
  static bool sameBits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }
  static bool sameBits(const Vector& v, const realtype* a) {
    for (int i = 0; i < v.size(); ++i)
      if (!sameBits(v[i], a[i])) return false;
    return true;
  }
  static void copyInto(Vector& v, const realtype* a) {
    for (int i = 0; i < v.size(); ++i) v[i] = a[i];
  }
  static void fromState(const State& s, N_Vector y) {
    realtype* a = N_VGetArrayPointer(y);
    const Vector& Y = s.getY();
    for (int i = 0; i < Y.size(); ++i) a[i] = Y[i];
  }
  static void check(int flag, const char* what) {
    if (flag < 0) throw std::runtime_error(std::string(what) + " failed: " + returnFlagName(flag));
  }
  void release() {
    if (mem_) CVodeFree(&mem_);
    if (LS_) SUNLinSolFree(LS_);
    if (A_) SUNMatDestroy(A_);
    if (y_) N_VDestroy(y_);
    if (yInterp_) N_VDestroy(yInterp_);
    yInterp_ = nullptr;
    mem_ = nullptr;
    LS_ = nullptr;
    A_ = nullptr;
    y_ = nullptr;
  }

  const MultibodySystem& system_;
  IntegratorSettings settings_;
  std::shared_ptr<WitnessSlot> slot_;
  SUNContext ctx_ = nullptr;
  void* mem_ = nullptr;
  N_Vector y_ = nullptr;
  N_Vector yInterp_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver LS_ = nullptr;
  int n_ = 0;
  double t_ = 0.0;
  std::int64_t steps_ = 0;
  std::int64_t rhsCalls_ = 0;
  IntegratorCounters banked_;  ///< CVODE's counters before its last CVodeReInit
  std::string lastError_;  ///< CVODE's last error message
  bool nonFinite_ = false;  ///< a non-finite state or derivative met since advanceTo began
  State state_;    ///< at the last accepted step; also the RHS and root-function workspace
  State current_;  ///< what state() reports
  State rootState_;  ///< state at the last witness crossing
  bool pendingRoot_ = false;
};

}  // namespace

std::unique_ptr<LoopIntegrator> makeCvodeIntegrator(const MultibodySystem& system,
                                                    const IntegratorSettings& settings,
                                                    std::shared_ptr<WitnessSlot> slot) {
  return std::make_unique<CvodeLoopIntegrator>(system, settings, std::move(slot));
}

}  // namespace causact
