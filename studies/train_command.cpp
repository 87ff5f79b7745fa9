#include "studies/train_command.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "causact/version.h"
#include "learning/learner_config.h"
#include "learning/model_file.h"
#include "learning/reach_trainer.h"
#include "learning/simple_trainer.h"
#include "learning/trial_record.h"
#include "studies/cli_errors.h"
#include "studies/learner_config_json.h"
#include "studies/locations.h"
#include "studies/output_files.h"
#include "studies/simulated_stage_world.h"

namespace causact {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// Runs `trials` trials of a stage in blocks of 100, printing progress to stderr after each.
/// `runBlock(n)` runs n trials and returns their records.
template <class RunBlock>
std::vector<learning::TrialRecord> trainWithProgress(const std::string& stage, int trials,
                                                     RunBlock runBlock) {
  constexpr int kBlock = 100;
  std::vector<learning::TrialRecord> curve;
  const auto t0 = std::chrono::steady_clock::now();
  for (int done = 0; done < trials;) {
    const int n = std::min(kBlock, trials - done);
    std::vector<learning::TrialRecord> block = runBlock(n);
    const double rate = learning::calcSuccessRate(block, 0, block.size());
    curve.insert(curve.end(), block.begin(), block.end());
    done += n;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cerr << stage << ": trial " << done << "/" << trials << ", success " << rate
              << " over the last " << n << ", noise " << curve.back().noise << ", store "
              << curve.back().storeSize << ", " << s << " s\n";
  }
  return curve;
}

}  // namespace

void runTrain(const TrainRequest& r) {
  if (r.stage != "reach" && r.stage != "simple")
    throw BadInput("train: unknown stage '" + r.stage + "' (expected reach or simple)");
  const learning::LearnerConfig config = resolveLearnerConfig(r.config);
  const std::vector<NamedLocation> locations =
      r.locations.empty() ? defaultLocations() : readLocationsCsv(r.locations);
  const std::vector<learning::Location> seen = locationsInSet(locations, "seen");
  if (r.stage == "simple" && seen.empty())
    throw BadInput("--locations: no location in set 'seen' to train on");
  learning::ModelFile model;
  if (r.stage == "simple") {
    if (r.models.empty()) throw BadInput("--models: train simple needs the reach model directory");
    const fs::path in = fs::path(r.models) / "model.causact";
    if (!fs::exists(in)) throw BadInput("--models: '" + in.string() + "' does not exist");
    try {
      model = learning::loadModelFile(in.string());
    } catch (const std::exception& e) {
      throw BadInput("--models: " + in.string() + ": " + e.what());
    }
    if (!model.reach) throw BadInput("--models: '" + in.string() + "' holds no reach network");
  }
  if (r.out.empty()) throw BadInput("--out: a directory is required");
  requireFreshDirectory(r.out);

  SimulatedStageWorld world{TrialSpec{}};
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<learning::TrialRecord> curve;
  int trials = 0;
  if (r.stage == "reach") {
    learning::ReachTrainerState state = learning::makeReachTrainerState(config.reach, r.seed);
    trials = config.reach.trials;
    curve = trainWithProgress(r.stage, trials, [&](int n) {
      return learning::trainReach(config.reach, state, world, n);
    });
    model.reach = state;
  } else {
    learning::SimpleTrainerState state = learning::makeSimpleTrainerState(config.simple, r.seed);
    trials = config.simple.trials;
    curve = trainWithProgress(r.stage, trials, [&](int n) {
      return learning::trainSimple(config.simple, state, model.reach->network, world, seen, n);
    });
    model.simple = state;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  fs::create_directories(r.out);
  std::ostringstream modelText, curveText;
  learning::writeModelFile(modelText, model);
  learning::writeLearningCurveCsv(curveText, curve);
  auto put = [&](const std::string& name, const std::string& text) {
    writeFileAtomically((fs::path(r.out) / name).string(), text);
  };
  put("model.causact", modelText.str());
  put("learning_" + r.stage + ".csv", curveText.str());
  put("locations.csv", locationsCsv(locations));
  put("config.json", learnerConfigJson(config).dump(2) + "\n");
  const json run = {{"version", kVersion},
                    {"command", "train"},
                    {"stage", r.stage},
                    {"seed", r.seed},
                    {"config", r.config},
                    {"trials", trials},
                    {"simulated_trials", world.trialCount()},
                    {"failed_trials", world.failureCount()},
                    {"success_rate_last_quarter",
                     learning::calcSuccessRate(curve, curve.size() * 3 / 4, curve.size())},
                    {"wall_s", wall},
                    {"trials_per_s", world.trialCount() / wall},
                    {"models_from", r.models.empty() ? json(nullptr) : json(r.models)}};
  put("run.json", run.dump(2) + "\n");
  std::cout << "trained " << r.stage << ": " << trials << " trials in " << wall << " s, success "
            << run["success_rate_last_quarter"].get<double>() << " over the last quarter\n"
            << "wrote " << r.out << "\n";
}

}  // namespace causact
