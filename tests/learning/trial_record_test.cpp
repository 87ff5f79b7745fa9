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
  EXPECT_EQ(a[column("failure")], "");
  EXPECT_EQ(a[column("fallback_reason")], "");
}

// A failed trial's label and a fallback's reason, whose integrator message holds commas and
// quotes, come back cell for cell.
TEST(LearningCurveCsv, FailureLabelAndFallbackReasonSurviveAsCells) {
  TrialRecord diverged;
  diverged.failed = true;
  diverged.outcome = "failed";
  diverged.simulation = {"diverged", ""};
  TrialRecord rescued;
  rescued.simulation = {"", "cvode integrator: CVODE exceeded 100000 evaluations at t = 0.5 s "
                            "(since the last restart: 9 steps, 3 \"Newton\" failures)"};
  const auto lines = csvLines({diverged, rescued});
  ASSERT_EQ(lines.size(), 3u);
  const auto header = splitCsvLine(lines[0]);
  ASSERT_GE(header.size(), 2u);
  EXPECT_EQ(header[header.size() - 2], "failure");
  EXPECT_EQ(header.back(), "fallback_reason");
  const auto a = splitCsvLine(lines[1]), b = splitCsvLine(lines[2]);
  ASSERT_EQ(a.size(), header.size());
  ASSERT_EQ(b.size(), header.size()) << lines[2];
  EXPECT_EQ(a[header.size() - 2], "diverged");
  EXPECT_EQ(a[header.size() - 1], "");
  EXPECT_EQ(b[header.size() - 2], "");
  EXPECT_EQ(b.back(), rescued.simulation.fallbackReason);
}

TEST(CsvField, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(csvField("plain text; no comma"), "plain text; no comma");
  EXPECT_EQ(csvField("a,b"), "\"a,b\"");
  EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csvField(""), "");
}

}  // namespace
}  // namespace causact::learning
