// Analytic StageWorld fakes for the trainer tests: simple closed-form rules, no physics.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "learning/random_draws.h"
#include "learning/stage_world.h"
#include "learning/trial_record.h"

namespace causact::learning::testing {

inline double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  double s = 0;
  for (int j = 0; j < 3; ++j) s += (a[j] - b[j]) * (a[j] - b[j]);
  return std::sqrt(s);
}

/// Table locations x ∈ [0.25, 0.55] m, y ∈ [−0.3, 0.3] m; the percept is linear in (x, y);
/// the goal that touches is a known linear function of the location.
class FakeWorld : public StageWorld {
 public:
  double touchTolerance = 0.5;  ///< touched iff ‖goal − g*‖ < this [rad]

  static std::array<double, 3> touchGoal(const Location& at) {
    return {1.2 * at.y + 0.1, 0.2 + 2.0 * (at.x - 0.25), 0.8 + 3.0 * (at.x - 0.25)};
  }

  Location randomReachableLocation(std::mt19937_64& rng) override {
    return {"random", drawUniform(rng, 0.25, 0.55), drawUniform(rng, -0.3, 0.3)};
  }
  Percept perceive(const Location& at, const std::string&) override {
    return {at.y / 0.4, (at.x - 0.4) / 0.2, 0.5 + at.x};
  }
  ReachResult reach(const Location& at, const std::string&,
                    const std::array<double, 3>& goal) override {
    ++reachCalls;
    const auto g = touchGoal(at);
    const double d = distance(goal, g);
    ReachResult r;
    if (d < touchTolerance) {
      r.touched = true;
      r.touchScore = 1.0 - d / touchTolerance;
      for (int j = 0; j < 3; ++j) r.bestTouchAngles[j] = g[j] + 0.25 * (goal[j] - g[j]);
    }
    return r;
  }
  /// reach() with the class that Δ = 0 falls into (the regions below), if it touched.
  ReachResult plainReach(const Location& at, const std::string& object,
                         const std::array<double, 3>& goal) override {
    ReachResult r = reach(at, object, goal);
    if (r.touched) r.richClass = simpleAction(at, object, goal, {0.0, 0.0, 0.0}).richClass;
    return r;
  }

  /// Rich class regions in perturbation space, shifted with the goal; grasp has two.
  struct Region {
    SimpleProgram program;
    std::array<double, 3> centre;
  };
  static inline const std::vector<Region> kDefaultRegions{
      {SimpleProgram::Grasp, {0.4, -0.3, 0.2}},
      {SimpleProgram::Grasp, {-0.3, -0.4, -0.4}},
      {SimpleProgram::Slap, {-0.4, 0.3, -0.3}},
      {SimpleProgram::Punch, {0.1, 0.4, 0.45}}};
  std::vector<Region> regions = kDefaultRegions;
  double regionRadius = 0.35;  ///< [rad]

  SimpleResult simpleAction(const Location&, const std::string&, const std::array<double, 3>& goal,
                            const std::array<double, 3>& delta) override {
    SimpleResult r;
    r.touched = true;
    double best = regionRadius;
    for (const Region& reg : regions) {
      std::array<double, 3> c = reg.centre;
      for (int j = 0; j < 3; ++j) c[j] += 0.15 * (goal[j] - 0.7);
      const double d = distance(delta, c);
      if (d < best) {
        best = d;
        r.richClass = reg.program;
        r.score = 1.0 - d / regionRadius;
      }
    }
    return r;
  }

  /// Each object's event happens iff Δ1 is near the object's centre and Δ2's first
  /// component is in the object's band.
  CausativeResult causativeAction(const Location&, const std::string& object,
                                  const std::array<double, 3>& goal,
                                  const std::array<double, 3>& d1,
                                  const std::array<double, 3>& d2) override {
    ++causativeCalls;
    CausativeResult r;
    std::array<double, 3> c;
    double band;
    CausativeAction e;
    if (object == "lever") {
      c = {0.3, 0.2, -0.2}, band = 0.3, e = CausativeAction::Bend;
    } else if (object == "door") {
      c = {-0.3, 0.0, 0.3}, band = -0.3, e = CausativeAction::Open;
    } else {
      c = {0.0, -0.3, 0.0}, band = 0.0, e = CausativeAction::Squash;
    }
    for (int j = 0; j < 3; ++j) c[j] += 0.1 * (goal[j] - 0.7);
    const double d = distance(d1, c);
    const double b = std::abs(d2[0] - band);
    if (d < 0.45 && b < 0.35) {
      r.event = e;
      r.score = 1.0 - 0.5 * (d / 0.45 + b / 0.35);
    }
    return r;
  }

  int reachCalls = 0;
  int causativeCalls = 0;
};

inline std::vector<Location> seenLocations() {
  return {{"s1", 0.30, -0.20}, {"s2", 0.35, 0.15}, {"s3", 0.45, -0.05}, {"s4", 0.50, 0.22}};
}

/// Checks a planned placement `at` and its record `r` against the seen location of the same
/// name: within ±`jitter` in x and in y, and the record carries the placement used. Returns
/// the larger of the two offsets [m] (−1 if no seen location has that name).
inline double checkJitteredPlacement(const Location& at, const TrialRecord& r,
                                     const std::vector<Location>& seen, double jitter) {
  const auto it = std::find_if(seen.begin(), seen.end(),
                               [&](const Location& l) { return l.name == at.name; });
  EXPECT_NE(it, seen.end()) << at.name;
  if (it == seen.end()) return -1.0;
  const double dx = std::abs(at.x - it->x), dy = std::abs(at.y - it->y);
  EXPECT_LE(dx, jitter);
  EXPECT_LE(dy, jitter);
  EXPECT_EQ(r.x, at.x);
  EXPECT_EQ(r.y, at.y);
  return std::max(dx, dy);
}

}  // namespace causact::learning::testing
