// Learning-curve CSV: one row per trial with the goal and perturbations that re-run it.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "learning/trial_record.h"
#include "tests/csv_cells.h"

namespace causact::learning {
namespace {

using causact::testing::splitCsvLine;

std::vector<std::string> csvLines(const std::vector<TrialRecord>& records) {
  std::ostringstream out;
  writeLearningCurveCsv(out, records);
  std::vector<std::string> lines;
  std::istringstream in(out.str());
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

TEST(LearningCurveCsv, RowsCarryGoalAndPerturbationsUnderTheirHeaders) {
  TrialRecord simple;
  simple.trial = 3;
  simple.goal = {0.25, 1.5, -0.125};
  simple.perturbation = {0.5, -0.5, 0.0625};
  simple.probe = true;
  TrialRecord causative = simple;
  causative.probe = false;
  causative.perturbation = {1, 2, 3, 4, 5, 6};
  causative.perturbationsEnded = 2;
  const auto lines = csvLines({simple, causative});
  ASSERT_EQ(lines.size(), 3u);
  const auto header = splitCsvLine(lines[0]);
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return header.size();
  };
  const auto a = splitCsvLine(lines[1]), b = splitCsvLine(lines[2]);
  ASSERT_EQ(a.size(), header.size());
  ASSERT_EQ(b.size(), header.size());
  EXPECT_EQ(a[column("trial")], "3");
  EXPECT_EQ(std::stod(a[column("goal_pitch")]), 1.5);
  EXPECT_EQ(std::stod(a[column("goal_elbow")]), -0.125);
  EXPECT_EQ(std::stod(a[column("delta1_elbow")]), 0.0625);
  EXPECT_EQ(a[column("delta2_az")], "");  // a simple action has one perturbation
  EXPECT_EQ(std::stod(b[column("delta2_az")]), 4.0);
  EXPECT_EQ(std::stod(b[column("delta2_elbow")]), 6.0);
  EXPECT_EQ(a[column("perturbations_ended")], "0");
  EXPECT_EQ(b[column("perturbations_ended")], "2");
  EXPECT_EQ(a[column("probe")], "1");
  EXPECT_EQ(b[column("probe")], "0");
}

}  // namespace
}  // namespace causact::learning
