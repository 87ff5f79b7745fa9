// Noise-free evaluation of trained stages at the locations of every set (paper §3,
// Figure 7), shared by `causact evaluate` and `causact curriculum`.
#pragma once

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "learning/learner_config.h"
#include "learning/model_file.h"
#include "learning/stage.h"
#include "learning/stage_world.h"
#include "learning/trial_record.h"
#include "studies/locations.h"
#include "studies/simulated_stage_world.h"

namespace causact {

/// How to evaluate.
struct EvaluationOptions {
  int trials = 1;                   ///< trials per (stage, request, location) cell
  std::uint64_t seed = 1;           ///< location jitter of repeated trials
  int threads = 1;                  ///< parallel workers; results do not depend on it
  std::vector<learning::Stage> stages;  ///< stages to evaluate; empty: all trained
  /// The objects each stage is evaluated on, as the models were trained (LearnerConfig's
  /// reach.object, simple.object and causative.objects with the events they afford).
  std::string reachObject = learning::ReachConfig{}.object;
  std::string simpleObject = learning::SimpleConfig{}.object;
  std::vector<learning::CausativeObject> causativeObjects =
      learning::CausativeConfig{}.objects;

  /// Each stage's trial length, d and reach tolerance, as the models were trained.
  StageTrials trialSettings;

  /// Takes the objects and the trial settings from `config`.
  void setFromConfig(const learning::LearnerConfig& config) {
    reachObject = config.reach.object;
    simpleObject = config.simple.object;
    causativeObjects = config.causative.objects;
    trialSettings = stageTrials(config);
  }
};

/// What an evaluation produced.
struct Evaluation {
  std::string csv;       ///< evaluation.csv text, one row per trial
  nlohmann::json summary;///< summary.json (without the models path)
  double wallSeconds = 0;
};

/// The stages `model` holds, in curriculum order.
std::vector<learning::Stage> trainedStages(const learning::ModelFile& model);

/// An evaluation planned in full up front and run one stage at a time, so that a stage can be
/// evaluated as soon as it is trained (`causact curriculum` evaluates reach and simple while
/// causative still trains). Every trial is planned at construction, stage by stage in the
/// order given, each stage at the same placements (a location's k-th trial puts the object at
/// the same jittered spot for every stage), and results land in plan order, so they do not
/// depend on which stages run when, in which order, on the thread count, or on which other
/// stages are evaluated with a stage.
class EvaluationRun {
 public:
  /// Plans the trials of `stages`, in that order (evaluateModel: as the user named them, or
  /// trainedStages).
  /// @throws BadInput if options are out of range or `locations` is empty.
  EvaluationRun(std::vector<learning::Stage> stages, const std::vector<NamedLocation>& locations,
                EvaluationOptions options);

  /// Runs the planned trials of `stage` with `model`'s networks on options.threads worlds;
  /// returns its wall time [s]. Calls for distinct stages may run at once on several threads.
  /// @throws BadInput if the stage was not planned, already ran or is not in `model`.
  double runStage(learning::Stage stage, const learning::ModelFile& model);

  /// The evaluation of every planned stage; wallSeconds is the sum of the stages' wall times.
  /// @throws std::logic_error if a planned stage has not run.
  Evaluation finish() const;

  const std::vector<learning::Stage>& stages() const { return stages_; }

  /// One planned trial; program set for simple, object for causative, neither for reach.
  struct Task {
    learning::Stage stage;
    std::string request;
    NamedLocation where;
    std::optional<learning::SimpleProgram> program;
    std::optional<learning::CausativeObject> object;
  };
  struct Row {
    learning::Stage stage = learning::Stage::Reach;
    std::string request;
    NamedLocation where;
    learning::TrialRecord record;
  };

 private:
  std::vector<learning::Stage> stages_;
  EvaluationOptions options_;
  std::vector<Task> tasks_;
  std::vector<Row> rows_;
  mutable std::mutex lock_;  ///< guards the fields below
  std::vector<learning::Stage> ran_;
  double wallSeconds_ = 0;
  int simulatedTrials_ = 0, failedTrials_ = 0, fallbackTrials_ = 0;
};

/// Runs every planned trial: reach (touch), simple (grasp, slap, punch each) and causative
/// (each object) at each location; repeated trials in a cell move the object by a seeded
/// uniform offset of up to 1 cm (the first is exact), the same offsets for every stage. Rates
/// are the mean over locations of each location's success fraction, per set, with per-program
/// and per-object rates; p-values: seen > unseen one-sided per stage, simple vs causative
/// two-sided (Student's unpaired t-tests over per-location rates of all sets, as in the paper). options.stages empty: every stage
/// `model` holds (trainedStages). One EvaluationRun, every stage run in turn.
/// @throws BadInput if a requested stage is not in `model` or options are out of range.
Evaluation evaluateModel(const learning::ModelFile& model,
                         const std::vector<NamedLocation>& locations,
                         const EvaluationOptions& options);

}  // namespace causact
