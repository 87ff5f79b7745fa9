// Integrators of the closed loop: SUNDIALS CVODE, and Simbody's own as references.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <Simbody.h>

namespace causact {

enum class IntegratorKind { Cvode, CPodes, RKMerson };

/// "cvode", "cpodes", "rkmerson".
const char* toString(IntegratorKind k);
/// Inverse of toString; throws std::invalid_argument naming the text.
IntegratorKind parseIntegratorKind(const std::string& s);

/// Tolerances and limits of an integration.
struct IntegratorSettings {
  IntegratorKind kind = IntegratorKind::Cvode;
  /// Relative error tolerance (Simbody's "accuracy"; CVODE's reltol) [-].
  double accuracy = 1e-4;
  /// CVODE absolute tolerance on every state (rad, rad/s, m, rad·s) = accuracy × this.
  /// 1 matches Simbody's integrators, whose error weights are 1 per unit of q and u.
  double absoluteScale = 1.0;
  double maxStep = 0.02;              ///< largest internal step [s]
  double minStep = 1e-9;              ///< CVODE: smaller steps mean divergence [s]
  /// Internal steps per trial before giving up (a healthy 2 s trial in
  /// contact takes a few thousand).
  std::int64_t maxSteps = 200'000;
  /// Equations-of-motion evaluations per trial before giving up: a healthy 2 s trial pressing
  /// the cylinder takes about 5 k, while a stiff stall can spend minutes inside a few steps
  /// (choice measured: docs/experiments.md, "Integration: evaluation budget and fallback").
  std::int64_t maxRhsEvaluations = 100'000;
  /// A speed of any mobility (arm, hand or object) above this in an accepted state ends the
  /// integration as diverged: healthy trials stay below 140 [rad/s or m/s]
  /// (choice measured: docs/experiments.md, "Diverging trials: the runaway speed").
  double runawaySpeed = 1000;
  /// When the integration fails, the trial runs again from its start with this integrator
  /// (runTrial; none, or the same kind: the failure stands). A failure that stands costs a
  /// second budget (maxRhsEvaluations) in the fallback. The BDF methods' Newton iterations
  /// can stop converging where the palm slides on the table under a strong push; RK-Merson
  /// has no Newton iteration (choice measured: docs/experiments.md, "Integration: evaluation
  /// budget and fallback").
  std::optional<IntegratorKind> fallback = IntegratorKind::RKMerson;
};

/// A zero crossing (from positive to non-positive) that stops the integration,
/// e.g. the hand reaching distance d of the target. Evaluated at Stage::Position.
using Witness = std::function<double(const SimTK::State&)>;

/// What an integration has cost since initialize(), across reinitialize() (the phase switches):
/// the counts the profile reports (docs/performance.md). −1: the integrator does not report it.
struct IntegratorCounters {
  std::int64_t steps = 0;           ///< accepted internal steps
  std::int64_t rhsEvaluations = 0;  ///< equations-of-motion evaluations, Jacobian columns included
  /// Of those, evaluations spent on difference-quotient Jacobian columns (CVODE only).
  std::int64_t jacobianRhsEvaluations = -1;
  std::int64_t jacobianEvaluations = -1;  ///< Newton Jacobians formed (CVODE only)
  std::int64_t newtonSetups = -1;         ///< Newton-matrix (I − γJ) setups (CVODE only)
  std::int64_t newtonIterations = -1;     ///< nonlinear iterations (CVODE, CPodes)
  std::int64_t newtonFailures = -1;       ///< nonlinear convergence failures (CVODE, CPodes)
  std::int64_t errorTestFailures = 0;     ///< steps rejected by the local error test
  std::int64_t restarts = 0;              ///< reinitialize() calls
};

/// Why advanceTo() returned.
struct AdvanceResult {
  enum Kind { ReachedTime, WitnessCrossed, Failed } kind = ReachedTime;
  std::string message;  ///< for Failed: what the integrator reported
  /// For Failed: the state ran away (findRunaway, or the equations met a non-finite state
  /// or derivative), not merely a step the integrator could not take.
  bool diverged = false;
};

/// What ran away in `s`, "" if nothing: the first coordinate or speed that is not finite, or
/// the first speed above `speedLimit` [rad/s or m/s], with its value and the time.
std::string findRunaway(const SimTK::State& s, double speedLimit);

/// Advances a Simbody system from a state; the same interface over CVODE
/// (BDF, dense Newton) and Simbody's CPodes and Runge–Kutta–Merson.
///
/// advanceTo(t) stops at t, or earlier at the witness's crossing (localized to
/// the integrator's accuracy). state() is then the state at that time; a
/// caller may change discrete variables through updState() and must then call
/// reinitialize() before the next advanceTo(). After a crossing updState() is
/// the state at the crossing; after reaching t it is CVODE's state at t, but
/// Simbody's integrators' advanced state, at t or up to one step past it
/// (they interpolate the report at t). After Failed, state() is the last state the
/// integrator accepted. state() is not necessarily realized: realize the stage you read.
class LoopIntegrator {
 public:
  virtual ~LoopIntegrator() = default;
  virtual void initialize(const SimTK::State& state) = 0;
  virtual AdvanceResult advanceTo(double t) = 0;
  virtual const SimTK::State& state() const = 0;
  virtual SimTK::State& updState() = 0;
  virtual void reinitialize() = 0;
  /// Steps, evaluations and the Newton iteration's work since initialize().
  virtual IntegratorCounters counters() const = 0;
};

/// The witness slot the system's event machinery reads; set before integrating.
struct WitnessSlot {
  Witness witness;
  double value(const SimTK::State& s) const { return witness ? witness(s) : 1.0; }
};

/// Registers the event trigger Simbody's integrators need for `slot`
/// (call before realizeTopology()).
void addWitnessTrigger(SimTK::MultibodySystem& system, std::shared_ptr<WitnessSlot> slot);

/// Makes an integrator of `settings.kind` for `system`. The system must carry
/// the witness trigger from addWitnessTrigger() if a witness is used.
std::unique_ptr<LoopIntegrator> makeLoopIntegrator(const SimTK::MultibodySystem& system,
                                                   const IntegratorSettings& settings,
                                                   std::shared_ptr<WitnessSlot> slot);

/// The CVODE backend (defined in cvode_integrator.cpp, the only place CVODE is visible).
std::unique_ptr<LoopIntegrator> makeCvodeIntegrator(const SimTK::MultibodySystem& system,
                                                    const IntegratorSettings& settings,
                                                    std::shared_ptr<WitnessSlot> slot);

}  // namespace causact
