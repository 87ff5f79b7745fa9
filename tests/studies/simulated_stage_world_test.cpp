// The simulator behind the learner's interface: the reach network's default input scaling
// covers what the default eye sees over the reachable region, and uses most of it.
#include "studies/simulated_stage_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

}  // namespace
}  // namespace causact
