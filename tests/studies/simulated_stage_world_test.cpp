// The simulator behind the learner's interface: the reach network's default input scaling
// covers what the default eye sees over the reachable region, and uses most of it.
#include "studies/simulated_stage_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "learning/learner_config.h"

namespace causact {
namespace {

TEST(SimulatedStageWorld, DefaultPerceptRangesCoverTheReachableRegion) {
  SimulatedStageWorld world{TrialSpec{}};
  const TableWorkspace ws;
  const learning::PerceptRanges ranges;
  std::array<double, 3> lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  // the region's boundary: both arcs and both radial edges, 5 points each
  for (int i = 0; i <= 4; ++i) {
    const double f = i / 4.0;
    const double az = ws.minAzimuth + f * (ws.maxAzimuth - ws.minAzimuth);
    const double r = ws.minRadius + f * (ws.maxRadius - ws.minRadius);
    for (const auto& [rr, aa] : {std::pair{ws.minRadius, az}, std::pair{ws.maxRadius, az},
                                 std::pair{r, ws.minAzimuth}, std::pair{r, ws.maxAzimuth}}) {
      const double rin = rr + (rr == ws.minRadius ? 1e-6 : -1e-6);
      const auto p = world.perceive({"edge", rin * std::cos(aa), rin * std::sin(aa)}, "cylinder");
      const std::array<double, 3> v{p.centroidX, p.centroidY, p.depth};
      for (int k = 0; k < 3; ++k) {
        EXPECT_GT(v[k], ranges.lo[k]) << "input " << k << " at r " << rin << " az " << aa;
        EXPECT_LT(v[k], ranges.hi[k]) << "input " << k << " at r " << rin << " az " << aa;
        lo[k] = std::min(lo[k], v[k]);
        hi[k] = std::max(hi[k], v[k]);
      }
    }
  }
  for (int k = 0; k < 3; ++k)
    EXPECT_GT((hi[k] - lo[k]) / (ranges.hi[k] - ranges.lo[k]), 0.6) << "input " << k;
}

TEST(SimulatedStageWorld, RandomLocationsAreUniformInRadiusAndAzimuth) {
  SimulatedStageWorld world{TrialSpec{}};
  const TableWorkspace ws;
  std::mt19937_64 rng(7);
  const int n = 20000;
  int inner = 0;  // in the nearest tenth of the radial range
  double sumR = 0, sumA = 0;
  for (int i = 0; i < n; ++i) {
    const auto at = world.randomReachableLocation(rng);
    ASSERT_TRUE(ws.contains(at.x, at.y)) << at.x << " " << at.y;
    const double r = std::hypot(at.x, at.y), a = std::atan2(at.y, at.x);
    sumR += r;
    sumA += a;
    inner += r < ws.minRadius + 0.1 * (ws.maxRadius - ws.minRadius);
  }
  // means of uniform distributions, within 4 standard errors
  const double dr = ws.maxRadius - ws.minRadius, da = ws.maxAzimuth - ws.minAzimuth;
  EXPECT_NEAR(sumR / n, ws.minRadius + 0.5 * dr, 4 * dr / std::sqrt(12.0 * n));
  EXPECT_NEAR(sumA / n, ws.minAzimuth + 0.5 * da, 4 * da / std::sqrt(12.0 * n));
  EXPECT_NEAR(inner / double(n), 0.1, 4 * std::sqrt(0.09 / n));
}

TEST(SimulatedStageWorld, EachStageRunsItsOwnTrialSettings) {
  // a goal that touches the cylinder at (0.44, 0) about 0.35 s into the reach
  const learning::Location at{"seen5", 0.44, 0.0};
  const std::array<double, 3> goal{-0.21, 1.215, 1.215}, zero{0.0, 0.0, 0.0};
  StageTrials stages;
  stages.reach.duration = 0.1;  // too short to arrive
  SimulatedStageWorld world{TrialSpec{}, stages};
  EXPECT_FALSE(world.reach(at, "cylinder", goal).touched);
  EXPECT_TRUE(world.simpleAction(at, "cylinder", goal, zero).touched);
  stages.reach.duration = 2.0;
  stages.simple.duration = 0.1;
  SimulatedStageWorld other{TrialSpec{}, stages};
  EXPECT_TRUE(other.reach(at, "cylinder", goal).touched);
  EXPECT_FALSE(other.simpleAction(at, "cylinder", goal, zero).touched);
}

TEST(SimulatedStageWorld, ResultsCountThePerturbationPhasesThatEnded) {
  const learning::Location at{"seen5", 0.44, 0.0};
  // a goal 0.14 rad to the right of the touch posture at seen5, so that the cylinder does not
  // stop the arm short of it (a touch goal leans into the object and is not reached)
  const std::array<double, 3> goal{-0.35, 1.215, 1.215}, zero{0.0, 0.0, 0.0};
  SimulatedStageWorld world{TrialSpec{}};
  // a zero perturbation ends at once (its posture is the goal's, the arm starts far from it:
  // the hand comes within d first), so does a zero Δ1 once the arm arrives
  EXPECT_EQ(world.simpleAction(at, "cylinder", goal, zero).perturbationsEnded, 1);
  EXPECT_EQ(world.causativeAction(at, "cylinder", goal, zero, zero).perturbationsEnded, 2);
  // a trial too short for the arm to reach goal + Δ1 ends none
  StageTrials brief;
  brief.causative.duration = 0.1;
  SimulatedStageWorld hurried{TrialSpec{}, brief};
  EXPECT_EQ(hurried.causativeAction(at, "cylinder", goal, zero, zero).perturbationsEnded, 0);
}

TEST(SimulatedStageWorld, PlainReachRunsToTheEndAndReportsItsRichClass) {
  // With the unfiltered swing out of rest of world revision 8 (set-point filter off), a
  // plain reach to this goal at seen5 (a seed-3 reach network's, at the nominal placement)
  // lands on the table to the right of the cylinder, creeps left past the goal's azimuth,
  // and holds the cylinder between thumb and fingers from 0.9 s on (`causact trial`: grasp,
  // held 1.15 s). reach() stops at the first full touch, before.
  const learning::Location seen5{"seen5", 0.44, 0.0};
  const std::array<double, 3> grasping{-0.19598447203191549, 1.228756853218022,
                                       1.0894741596541582};
  TrialSpec unfiltered;
  unfiltered.pid.setPointOmega = 0;
  SimulatedStageWorld world{unfiltered, StageTrials{}};
  const learning::ReachResult stopped = world.reach(seen5, "cylinder", grasping);
  EXPECT_TRUE(stopped.touched);
  EXPECT_FALSE(stopped.richClass.has_value());
  const learning::ReachResult plain = world.plainReach(seen5, "cylinder", grasping);
  ASSERT_FALSE(plain.failed);
  EXPECT_TRUE(plain.touched);
  ASSERT_TRUE(plain.richClass.has_value());
  EXPECT_EQ(*plain.richClass, learning::SimpleProgram::Grasp);
  // the smooth reach out of rest of the default world (revision 9) only touches there
  const learning::ReachResult smooth =
      SimulatedStageWorld{TrialSpec{}, StageTrials{}}.plainReach(seen5, "cylinder", grasping);
  ASSERT_FALSE(smooth.failed);
  EXPECT_TRUE(smooth.touched);
  EXPECT_FALSE(smooth.richClass.has_value());
  // the same network's goal at seen2 only touches
  const learning::Location seen2{"seen2", 0.34, 0.0};
  const learning::ReachResult touch =
      world.plainReach(seen2, "cylinder", {-0.134, 1.5467, 1.4135});
  EXPECT_TRUE(touch.touched);
  EXPECT_FALSE(touch.richClass.has_value());
}

// The trial's failure label and a fallback's reason reach the learner's results, from which
// the learning curves and evaluation.csv write them: a runaway loop (anti-damped PID, torque
// limits lifted) is "diverged" in all three stages' results; a healthy reach carries nothing.
TEST(SimulatedStageWorld, ResultsCarryTheFailureLabelAndTheFallbackReason) {
  TrialSpec runaway;
  runaway.pid.kd = {-1e5, -1e5, -1e5};
  runaway.pid.torqueLimit = {1e12, 1e12, 1e12};
  SimulatedStageWorld world{runaway, StageTrials{}};
  const learning::Location at{"seen2", 0.34, 0.0};
  const std::array<double, 3> goal{0.0, 1.0, 1.2};
  const learning::ReachResult reach = world.reach(at, "cylinder", goal);
  EXPECT_TRUE(reach.failed);
  EXPECT_EQ(reach.simulation.failure, TrialFailure::kDiverged);
  // the default fallback (RK-Merson) ran after CVODE diverged; it diverged too and got less
  // far, or further: either way the reason names CVODE's label when the fallback's run is kept
  if (!reach.simulation.fallbackReason.empty()) {
    EXPECT_EQ(reach.simulation.fallbackReason.rfind("cvode diverged: ", 0), 0u);
  }
  const learning::SimpleResult simple = world.simpleAction(at, "cylinder", goal, {0.1, 0, 0});
  EXPECT_TRUE(simple.failed);
  EXPECT_EQ(simple.simulation.failure, TrialFailure::kDiverged);
  const learning::CausativeResult causative =
      world.causativeAction(at, "lever", goal, {0.1, 0, 0}, {0, 0.1, 0});
  EXPECT_TRUE(causative.failed);
  EXPECT_EQ(causative.simulation.failure, TrialFailure::kDiverged);
  EXPECT_EQ(world.failureCount(), 3);

  const learning::ReachResult healthy = SimulatedStageWorld{TrialSpec{}, StageTrials{}}.reach(at, "cylinder", goal);
  EXPECT_FALSE(healthy.failed);
  EXPECT_EQ(healthy.simulation, learning::SimulationNote{});
}

}  // namespace
}  // namespace causact
