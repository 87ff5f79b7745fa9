// The failure study: evaluation rows read back exactly, re-runs reproduce the evaluation's
// outcomes, counterfactual specs change only the controller, and the attribution counts what
// a hand count of constructed trials gives.
#include "studies/failure_study.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "learning/causative_trainer.h"
#include "learning/reach_trainer.h"
#include "learning/simple_trainer.h"
#include "studies/cli_errors.h"
#include "studies/learner_config_json.h"
#include "studies/model_evaluation.h"

namespace causact {
namespace {

namespace fs = std::filesystem;

/// A file under the temporary directory holding `text`, removed with the object.
struct TempFile {
  explicit TempFile(const std::string& text)
      : path(fs::temp_directory_path() /
             ("causact_failure_study_" + std::to_string(getpid()) + "_" + std::to_string(++n))) {
    std::ofstream(path) << text;
  }
  ~TempFile() { fs::remove(path); }
  fs::path path;
  static inline int n = 0;
};

/// The evaluation of untrained smoke networks at one seen and one unseen location, one
/// trial per cell: 2 reach, 6 simple and 6 causative rows.
Evaluation smokeEvaluation(const learning::LearnerConfig& config) {
  learning::ModelFile m;
  m.reach = learning::makeReachTrainerState(config.reach, 11);
  m.simple = learning::makeSimpleTrainerState(config.simple, 12);
  m.causative = learning::makeCausativeTrainerState(config.causative, 13);
  std::vector<NamedLocation> two;
  for (const char* set : {"seen", "unseen"})
    for (const NamedLocation& l : defaultLocations())
      if (l.set == set) {
        two.push_back(l);
        break;
      }
  EvaluationOptions o;
  o.setFromConfig(config);
  return evaluateModel(m, two, o);
}

TEST(FailureStudy, ReRunsReproduceTheEvaluationFromItsCsv) {
  const learning::LearnerConfig config = resolveLearnerConfig("smoke");
  const Evaluation e = smokeEvaluation(config);
  const TempFile csv(e.csv);
  const std::vector<EvaluationRow> rows = readEvaluationCsv(csv.path.string());
  ASSERT_EQ(rows.size(), 2u + 6u + 6u);
  EXPECT_EQ(rows[0].stage, learning::Stage::Reach);
  EXPECT_TRUE(rows[0].perturbations.empty());
  EXPECT_EQ(rows[2].stage, learning::Stage::Simple);
  EXPECT_EQ(rows[2].perturbations.size(), 1u);
  EXPECT_EQ(rows.back().stage, learning::Stage::Causative);
  EXPECT_EQ(rows.back().perturbations.size(), 2u);
  const std::vector<StudiedTrial> one = runFailureStudy(rows, config, 1);
  const std::vector<StudiedTrial> two = runFailureStudy(rows, config, 2);
  ASSERT_EQ(one.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_TRUE(one[i].reproduced) << "row " << i;
    EXPECT_EQ(one[i].counterfactualSuccess.size(), counterfactuals().size());
    EXPECT_EQ(one[i].counterfactualLabel, two[i].counterfactualLabel) << "row " << i;
    EXPECT_EQ(one[i].velocityShare, two[i].velocityShare) << "row " << i;
  }
  EXPECT_EQ(failuresCsv(one), failuresCsv(two));
}

TEST(FailureStudy, AMalformedEvaluationFileIsRefusedNamingTheLine) {
  const learning::LearnerConfig config = resolveLearnerConfig("smoke");
  const std::string text = smokeEvaluation(config).csv;
  const std::string header = text.substr(0, text.find('\n') + 1);
  const std::string first = text.substr(header.size(), text.find('\n', header.size()) + 1 - header.size());
  auto error = [](const std::string& t) {
    const TempFile f(t);
    try {
      readEvaluationCsv(f.path.string());
    } catch (const BadInput& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("stage,x\n" + first).find("not an evaluation.csv"), std::string::npos);
  EXPECT_NE(error(header + "reach,reach,seen1\n").find(":2: expected 21 cells"), std::string::npos);
  // a file written before the fallback_reason column is read as it was
  const std::string oldHeader = header.substr(0, header.rfind(",fallback_reason")) + "\n";
  ASSERT_NE(oldHeader, header);
  const std::string oldFirst = first.substr(0, first.rfind(',')) + "\n";
  EXPECT_EQ(error(oldHeader + oldFirst), "");
  EXPECT_NE(error(oldHeader + "reach,reach,seen1\n").find(":2: expected 20 cells"), std::string::npos);
  std::string bad = first;
  bad.replace(0, 5, "grasp");
  EXPECT_NE(error(header + first + bad).find(":3: unknown stage 'grasp'"), std::string::npos);
  std::string nan = first;  // the placement's x made unreadable
  nan.replace(nan.find("seen,") + 5, 1, "x");
  EXPECT_NE(error(header + nan).find(":2: x,y"), std::string::npos) << error(header + nan);
  EXPECT_NE(error("").find("not an evaluation.csv"), std::string::npos);
  EXPECT_THROW(readEvaluationCsv("/nonexistent/evaluation.csv"), BadInput);
}

TEST(FailureStudy, ACounterfactualSpecChangesOnlyTheController) {
  const learning::LearnerConfig config = learning::makeDefaultLearnerConfig();
  EvaluationRow row;
  row.stage = learning::Stage::Causative;
  row.request = "door";
  row.x = 0.4;
  row.y = 0.05;
  row.goal = {0.1, 9.0, 1.0};  // pitch beyond its range: clamped as the evaluation clamps it
  row.perturbations = {{0.1, 0, 0}, {0, 0.2, 0}};
  const TrialSpec plain = makeRowSpec(row, config);
  EXPECT_EQ(plain.object, "door");
  EXPECT_EQ(plain.schedule.goal[1], plain.world.arm.range[1].high);
  EXPECT_EQ(plain.schedule.removalDistance, config.causative.trial.removalDistance);
  EXPECT_FALSE(plain.stopAtFullTouch);
  EXPECT_EQ(plain.feedforward, FeedforwardKind::None);
  for (const Counterfactual& c : counterfactuals()) {
    const TrialSpec s = makeRowSpec(row, config, c);
    EXPECT_EQ(s.feedforward, c.feedforward) << c.name;
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(s.pid.kp[j], plain.pid.kp[j] * c.gainScale) << c.name;
      EXPECT_EQ(s.pid.kd[j], plain.pid.kd[j] * c.gainScale) << c.name;
      EXPECT_EQ(s.pid.torqueLimit[j], plain.pid.torqueLimit[j]) << c.name;
    }
    EXPECT_EQ(s.schedule.goal, plain.schedule.goal);
    EXPECT_EQ(s.schedule.perturbations, plain.schedule.perturbations);
  }
  EXPECT_EQ(requestedOutcome(row, config).event, ObjectEvent::Open);
  row.request = "banana";
  EXPECT_THROW(requestedOutcome(row, config), BadInput);
  row.stage = learning::Stage::Reach;
  EXPECT_TRUE(makeRowSpec(row, config).stopAtFullTouch);
}

/// A studied trial of `stage` and `set` with the plain and the counterfactual successes.
StudiedTrial studied(learning::Stage stage, const std::string& set, bool success,
                     const std::vector<bool>& counterfactual) {
  StudiedTrial t;
  t.row.stage = stage;
  t.row.request = "reach";
  t.row.set = set;
  t.success = success;
  t.counterfactualSuccess = counterfactual;
  t.counterfactualLabel.assign(counterfactual.size(), "success");
  t.velocityShare = success ? 0.1 : 0.3;
  return t;
}

TEST(FailureStudy, TheAttributionCountsRescuesAndBreaksAsByHand) {
  using learning::Stage;
  // 4 reach trials: 2 failed (gravity rescues one, computed torque both), 2 successful
  // (gains-x2 breaks one)
  const std::vector<StudiedTrial> trials{
      studied(Stage::Reach, "seen", false, {true, false, false, true, false}),
      studied(Stage::Reach, "unseen", false, {false, false, false, true, false}),
      studied(Stage::Reach, "seen", true, {true, true, true, true, false}),
      studied(Stage::Reach, "unseen", true, {true, true, true, true, true})};
  const nlohmann::json s = summarizeFailureStudy(trials);
  const nlohmann::json& reach = s["stages"]["reach"];
  EXPECT_EQ(reach["trials"], 4);
  EXPECT_EQ(reach["failures"], 2);
  EXPECT_EQ(reach["counterfactuals"]["gravity"]["rescued"], 1);
  EXPECT_DOUBLE_EQ(reach["counterfactuals"]["gravity"]["rescued_share"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(reach["counterfactuals"]["computed-torque"]["rescued_share"].get<double>(), 1.0);
  EXPECT_EQ(reach["counterfactuals"]["gains-x2"]["broken"], 1);
  EXPECT_DOUBLE_EQ(reach["counterfactuals"]["gains-x2"]["broken_share"].get<double>(), 0.5);
  EXPECT_EQ(reach["counterfactuals"]["velocity"]["broken"], 0);
  EXPECT_EQ(s["by_set"]["reach/seen"]["failures"], 1);
  EXPECT_EQ(s["by_set"]["reach/unseen"]["counterfactuals"]["computed-torque"]["rescued"], 1);
  EXPECT_DOUBLE_EQ(reach["velocity_share"]["failed_mean"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(reach["velocity_share"]["successful_mean"].get<double>(), 0.1);
  EXPECT_EQ(s["counterfactual_order"].size(), counterfactuals().size());
}

}  // namespace
}  // namespace causact
