// An evaluation run stage by stage, in any order and on any number of threads, is the
// evaluation of the whole model (what `causact curriculum` relies on to evaluate each stage
// as soon as it is trained).
#include "studies/model_evaluation.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "learning/causative_trainer.h"
#include "learning/reach_trainer.h"
#include "learning/simple_trainer.h"
#include "studies/cli_errors.h"
#include "studies/learner_config_json.h"
#include "tests/csv_cells.h"

namespace causact {
namespace {

/// Untrained networks of every stage (their trials still run, succeed or fail).
learning::ModelFile makeUntrainedModel(const learning::LearnerConfig& c) {
  learning::ModelFile m;
  m.reach = learning::makeReachTrainerState(c.reach, 11);
  m.simple = learning::makeSimpleTrainerState(c.simple, 12);
  m.causative = learning::makeCausativeTrainerState(c.causative, 13);
  return m;
}

/// One seen and one unseen built-in location.
std::vector<NamedLocation> twoLocations() {
  std::vector<NamedLocation> all = defaultLocations(), two;
  for (const char* set : {"seen", "unseen"})
    for (const NamedLocation& l : all)
      if (l.set == set) {
        two.push_back(l);
        break;
      }
  return two;
}

TEST(EvaluationRun, StagesRunInAnyOrderGiveTheWholeModelsEvaluation) {
  const learning::LearnerConfig config = resolveLearnerConfig("smoke");
  const learning::ModelFile model = makeUntrainedModel(config);
  EvaluationOptions o;
  o.trials = 2;  // the second trial of a cell is jittered: the plan's draws must line up
  o.seed = 5;
  o.setFromConfig(config);
  const std::vector<NamedLocation> locations = twoLocations();
  ASSERT_EQ(locations.size(), 2u);
  const Evaluation whole = evaluateModel(model, locations, o);

  o.threads = 2;
  using learning::Stage;
  EvaluationRun run({Stage::Reach, Stage::Simple, Stage::Causative}, locations, o);
  EXPECT_THROW(run.finish(), std::logic_error);  // nothing has run yet
  for (Stage stage : {Stage::Causative, Stage::Reach, Stage::Simple})
    EXPECT_GT(run.runStage(stage, model), 0);
  EXPECT_THROW(run.runStage(Stage::Reach, model), BadInput);  // already ran
  const Evaluation staged = run.finish();
  EXPECT_EQ(staged.csv, whole.csv);
  EXPECT_EQ(staged.summary, whole.summary);
  EXPECT_EQ(whole.summary["simulated_trials"], 2 * 2 * (1 + 3 + 3));
}

/// The rows of `csv` (header first) whose stage column is `stage`.
std::string rowsOfStage(const std::string& csv, const std::string& stage) {
  std::istringstream in(csv);
  std::string line, out;
  std::getline(in, line);
  out = line + "\n";
  while (std::getline(in, line))
    if (line.rfind(stage + ",", 0) == 0) out += line + "\n";
  return out;
}

// `causact evaluate --stages simple` on a curriculum's models gives the curriculum's simple
// rows: a stage's trials are placed the same whichever stages are evaluated with it.
TEST(EvaluationRun, AStageEvaluatedAloneGivesItsRowsOfTheWholeEvaluation) {
  const learning::LearnerConfig config = resolveLearnerConfig("smoke");
  const learning::ModelFile model = makeUntrainedModel(config);
  EvaluationOptions o;
  o.trials = 3;  // repeats are jittered: their placements must not depend on the other stages
  o.seed = 7;
  o.setFromConfig(config);
  const std::vector<NamedLocation> locations = twoLocations();
  const Evaluation whole = evaluateModel(model, locations, o);
  for (learning::Stage s : {learning::Stage::Simple, learning::Stage::Causative}) {
    const std::string stage = learning::toString(s);
    o.stages = {s};
    const Evaluation alone = evaluateModel(model, locations, o);
    EXPECT_EQ(alone.csv, rowsOfStage(whole.csv, stage)) << stage;
    EXPECT_EQ(alone.summary[stage], whole.summary[stage]) << stage;
  }
  // and every stage's k-th trial at a location is at one spot
  std::istringstream in(whole.csv);
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::set<std::string>> spots;  // location → distinct "x,y"
  std::map<std::string, int> rowsAt;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = testing::splitCsvLine(line);
    ASSERT_GE(f.size(), 6u);
    spots[f[2]].insert(f[4] + "," + f[5]);
    ++rowsAt[f[2]];
  }
  ASSERT_EQ(spots.size(), 2u);
  for (const auto& [where, xy] : spots) {
    EXPECT_EQ(xy.size(), 3u) << where;  // three distinct placements per cell, shared by all
    EXPECT_EQ(rowsAt[where], 3 * (1 + 3 + 3)) << where;
  }
}

TEST(EvaluationRun, RefusesStagesNotPlannedOrNotInTheModel) {
  const learning::LearnerConfig config = resolveLearnerConfig("smoke");
  learning::ModelFile model = makeUntrainedModel(config);
  EvaluationOptions o;
  o.setFromConfig(config);
  using learning::Stage;
  EvaluationRun run({Stage::Reach, Stage::Simple}, twoLocations(), o);
  EXPECT_THROW(run.runStage(Stage::Causative, model), BadInput);  // not planned
  model.simple.reset();
  EXPECT_THROW(run.runStage(Stage::Simple, model), BadInput);  // not in the model
  EXPECT_THROW(EvaluationRun({Stage::Reach}, {}, o), BadInput);
}

}  // namespace
}  // namespace causact
