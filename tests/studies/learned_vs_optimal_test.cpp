// The learned-versus-optimal study on constructed evaluation rows: a reach that touches the
// cylinder is matched, both optimal counterparts converge, cost at most what the learned
// movement costs in their own measure, and replay; a reach that touches nothing has no
// counterpart and is still counted.
#include <gtest/gtest.h>

#include <sstream>

#include "biomech/arm_kinematics.h"
#include "studies/learned_vs_optimal.h"

namespace causact {
namespace {

EvaluationRow reachRow(const std::string& location, double x, double y, const ArmAngles& goal) {
  EvaluationRow r;
  r.stage = learning::Stage::Reach;
  r.request = "reach";
  r.location = location;
  r.set = "seen";
  r.x = x;
  r.y = y;
  r.goal = goal;
  return r;
}

TEST(LearnedVsOptimal, MatchesATouchingReachAndCountsOneWithoutContact) {
  const ArmParameters arm;
  const HandParameters hand;
  const ArmAngles touching = *solvePalmCentre(arm, hand, {0.356, -0.044, 0.085});
  const ArmAngles high = *solvePalmCentre(arm, hand, {0.30, 0.20, 0.30});  // far above the table
  const std::vector<EvaluationRow> rows{reachRow("near", 0.40, 0.0, touching),
                                        reachRow("air", 0.40, 0.0, high)};
  const learning::LearnerConfig config = learning::makeDefaultLearnerConfig();
  LearnedVsOptimalOptions options;
  options.intervals = 30;
  options.threads = 2;
  const std::vector<LearnedVsOptimalRow> out = runLearnedVsOptimal(rows, config, options);
  ASSERT_EQ(out.size(), 2u);
  const LearnedVsOptimalRow& r = out[0];
  ASSERT_TRUE(r.matched) << "the reach must touch the cylinder";
  EXPECT_FALSE(r.velocityMatched);  // a touch of the cylinder: posture only
  ASSERT_EQ(r.optimal.size(), 2u);
  for (const OptimalCounterpart& c : r.optimal) {
    EXPECT_TRUE(c.solve.converged) << c.solve.status;
    EXPECT_EQ(c.angles.size(), r.t.size());
    // the optimal path ends where the learned one touched
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(c.angles.back()[j], r.learnedAngles.back()[j], 1e-6);
    EXPECT_GT(c.metrics.pathLength, 0.0);
  }
  EXPECT_GT(r.learnedEffort, r.optimal[0].effort);  // the effort optimum costs less effort
  EXPECT_FALSE(out[1].matched);
  EXPECT_TRUE(out[1].optimal.empty());

  // one CSV row per (trial, cost), one for the unmatched trial; same cells in every row
  std::istringstream csv(comparisonCsv(out));
  std::string line;
  std::getline(csv, line);
  const auto cells = [](const std::string& l) { return std::count(l.begin(), l.end(), ',') + 1; };
  const auto width = cells(line);
  int lines = 0;
  while (std::getline(csv, line)) {
    ++lines;
    EXPECT_EQ(cells(line), width) << line;
  }
  EXPECT_EQ(lines, 3);
  const nlohmann::json s = summarizeLearnedVsOptimal(out);
  EXPECT_EQ(s["trials"], 2);
  EXPECT_EQ(s["matched"], 1);
  EXPECT_EQ(s["solves"], 2);
  EXPECT_EQ(s["converged"].get<int>() + static_cast<int>(s["non_converged"].size()), 2);
  EXPECT_GE(s["by_cost"]["effort"]["touch/seen"]["effort_ratio"]["median"].get<double>(), 1.0);

  // the same on one thread
  options.threads = 1;
  EXPECT_EQ(comparisonCsv(runLearnedVsOptimal(rows, config, options)), comparisonCsv(out));
}

}  // namespace
}  // namespace causact
