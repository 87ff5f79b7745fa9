// Noise-free evaluation of trained stages at the locations of every set (paper §3,
// Figure 7), shared by `causact evaluate` and `causact curriculum`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "learning/learner_config.h"
#include "learning/model_file.h"
#include "studies/locations.h"
#include "studies/simulated_stage_world.h"

namespace causact {

/// How to evaluate.
struct EvaluationOptions {
  int trials = 1;                   ///< trials per (stage, request, location) cell
  std::uint64_t seed = 1;           ///< location jitter of repeated trials
  int threads = 1;                  ///< parallel workers; results do not depend on it
  std::vector<std::string> stages;  ///< subset of reach, simple, causative; empty: all trained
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
std::vector<std::string> trainedStages(const learning::ModelFile& model);

/// Runs every planned trial: reach (touch), simple (grasp, slap, punch each) and causative
/// (each object) at each location; repeated trials in a cell move the object by a seeded
/// uniform offset of up to 1 cm (the first is exact). Rates are the mean over locations of
/// each location's success fraction, per set, with per-program and per-object rates; p-values:
/// seen > unseen one-sided per stage, simple vs causative two-sided (Student's unpaired t-tests
/// over per-location rates of all sets, as in the paper).
/// @throws BadInput if a requested stage is not in `model` or options are out of range.
Evaluation evaluateModel(const learning::ModelFile& model,
                         const std::vector<NamedLocation>& locations,
                         const EvaluationOptions& options);

}  // namespace causact
