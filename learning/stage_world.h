// The interface through which the stage trainers see the world (paper §2.3, Appendix).
// Implemented by the simulator (studies/) and by analytic fakes in tests; learning/ knows no physics.
#pragma once

#include <array>
#include <optional>
#include <random>
#include <string>

#include "learning/random_draws.h"

namespace causact::learning {

/// Retinal input of the reach network (paper §2.3.1).
struct Percept {
  double centroidX = 0;  ///< target's retinal centroid, image right [−1, 1]
  double centroidY = 0;  ///< target's retinal centroid, image up [−1, 1]
  double depth = 0;      ///< eye-to-target distance from the physics [m]
};

/// Simple motor programs (paper §2.3.2).
enum class SimpleProgram { Grasp, Slap, Punch };
/// Caused actions: the action-planning units of the causative network (paper §2.3.3).
enum class CausativeAction { Squash, Bend, Open };

/// A place on the table where the object stands (frame W).
struct Location {
  std::string name;  ///< e.g. a row name of the locations file
  double x = 0;      ///< [m]
  double y = 0;      ///< [m]
};

/// `at` moved by a uniform draw in [−jitter, jitter] in x and in y [m]; the name is kept.
inline Location jitterLocation(const Location& at, double jitter, std::mt19937_64& rng) {
  if (jitter <= 0) return at;
  Location out = at;
  out.x += drawUniform(rng, -jitter, jitter);
  out.y += drawUniform(rng, -jitter, jitter);
  return out;
}

/// What the world says about a trial's simulation besides its outcome; both empty for a
/// trial that ran cleanly.
struct SimulationNote {
  std::string failure;         ///< label of a failure that stands ("integrator", "diverged")
  std::string fallbackReason;  ///< why a second integration made the record, "" if none
  bool operator==(const SimulationNote& o) const {
    return failure == o.failure && fallbackReason == o.fallbackReason;
  }
};

/// Outcome of a plain reach (stage 1).
struct ReachResult {
  bool touched = false;                   ///< any tactile signal
  double touchScore = 0;                  ///< best touch score of the trial [0–1]
  std::array<double, 3> bestTouchAngles{};///< arm joint angles at the best touch [rad]
  bool failed = false;                    ///< the simulation failed (never logged)
  SimulationNote simulation;              ///< the failure's label, any fallback's reason
  /// The rich tactile class that won, if any. Only StageWorld::plainReach sets it: reach()
  /// stops at the first full touch, too early for a grasp to be held.
  std::optional<SimpleProgram> richClass;
};

/// Outcome of a perturbed reach (stage 2).
struct SimpleResult {
  std::optional<SimpleProgram> richClass; ///< the rich tactile class that won, if any
  double score = 0;                       ///< its score [0–1]
  bool touched = false;
  bool failed = false;
  SimulationNote simulation;
  int perturbationsEnded = 0;             ///< 1 if Δ was removed (hand within d, or Δ reached)
};

/// Outcome of a two-perturbation reach on an articulated object (stage 3).
struct CausativeResult {
  std::optional<CausativeAction> event;   ///< event recognised from the object's motion, if any
  double score = 0;                       ///< its score [0–1]
  bool failed = false;
  SimulationNote simulation;
  /// Perturbation phases that ended: 0 (goal + Δ1 never reached), 1 (Δ2 still on at the
  /// end), 2 (Δ2 removed, the arm went for the goal).
  int perturbationsEnded = 0;
};

/// Runs trials; every angle is an arm joint angle (azimuth, pitch, elbow) [rad].
class StageWorld {
 public:
  virtual ~StageWorld() = default;
  /// A location anywhere in the arm's reachable region (stage 1).
  virtual Location randomReachableLocation(std::mt19937_64& rng) = 0;
  /// What the retina reports for `object` standing at `at`.
  virtual Percept perceive(const Location& at, const std::string& object) = 0;
  /// PID reach toward `goal` with `object` standing at `at`, stopped at the first full touch
  /// (Algorithm 1 logs the best touch before the hand presses on).
  virtual ReachResult reach(const Location& at, const std::string& object,
                            const std::array<double, 3>& goal) = 0;
  /// The same reach run to the trial's end, with the rich tactile class it produced: what a
  /// plain reach does (the evaluation's reach trials). It should almost never grasp, slap or
  /// punch: the paper's rich stimuli come from special trajectories.
  virtual ReachResult plainReach(const Location& at, const std::string& object,
                                 const std::array<double, 3>& goal) = 0;
  /// Reach toward goal + perturbation, the perturbation removed at distance d (paper §2.3.2).
  virtual SimpleResult simpleAction(const Location& at, const std::string& object,
                                    const std::array<double, 3>& goal,
                                    const std::array<double, 3>& perturbation) = 0;
  /// goal + Δ1 until reached, then goal + Δ2 until distance d, then goal (Algorithm 3).
  virtual CausativeResult causativeAction(const Location& at, const std::string& object,
                                          const std::array<double, 3>& goal,
                                          const std::array<double, 3>& delta1,
                                          const std::array<double, 3>& delta2) = 0;
};

}  // namespace causact::learning
