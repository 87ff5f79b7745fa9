#include "studies/stage_training.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>

#include "learning/causative_trainer.h"
#include "learning/reach_trainer.h"
#include "learning/simple_trainer.h"
#include "studies/cli_errors.h"
#include "studies/locations.h"
#include "studies/simulated_stage_world.h"

namespace causact {

namespace {

/// Runs `trials` trials in blocks of about 100, printing progress to stderr after each
/// block. `runBlock(n)` runs n trials and returns their records. A block is a whole number
/// of the stage's batches (`trialsPerUpdate`), so without cross-location probes blocks split
/// the trial loop exactly where one call for all trials would end a batch. With probes
/// (ProbeParams) a block ends after its n-th exploration trial, possibly on a short batch,
/// and the probes still waiting run at the start of the next block: the results are then
/// those of these blocks (fixed at 100 trials; deterministic, and independent of the thread
/// count), not of one call.
template <class RunBlock>
std::vector<learning::TrialRecord> trainWithProgress(const std::string& stage, int trials,
                                                     int trialsPerUpdate, RunBlock runBlock) {
  const int batch = std::max(1, trialsPerUpdate);
  const int kBlock = (100 + batch - 1) / batch * batch;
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

void requireStagePlacementsInside(const std::string& stage, const learning::LearnerConfig& config,
                                  const std::vector<learning::Location>& seen) {
  if (stage == "simple")
    requireJitteredPlacementsInside(seen, config.simple.placementJitter, "simple.placement_jitter_m");
  if (stage == "causative")
    requireJitteredPlacementsInside(seen, config.causative.placementJitter,
                                    "causative.placement_jitter_m");
}

StageRun trainStage(const std::string& stage, const learning::LearnerConfig& config,
                    std::uint64_t seed, const std::vector<learning::Location>& seen,
                    learning::ModelFile& model, int threads) {
  if (stage != "reach" && !model.reach)
    throw BadInput("--models: stage '" + stage + "' needs a trained reach network");
  if (stage != "reach" && seen.empty())
    throw BadInput("--locations: no location in set 'seen' to train on");
  if (threads < 1 || threads > 64) throw BadInput("--threads: must lie in [1, 64]");
  const SimulatedWorlds simulated(threads, stageTrials(config));
  const std::vector<learning::StageWorld*>& worlds = simulated.pointers();
  StageRun run;
  run.stage = stage;
  const auto t0 = std::chrono::steady_clock::now();
  if (stage == "reach") {
    learning::ReachTrainerState s = learning::makeReachTrainerState(config.reach, seed);
    run.curve = trainWithProgress(stage, config.reach.trials, config.reach.replay.trialsPerUpdate, [&](int n) {
      return learning::trainReach(config.reach, s, worlds, n);
    });
    model.reach = s;
  } else if (stage == "simple") {
    learning::SimpleTrainerState s = learning::makeSimpleTrainerState(config.simple, seed);
    run.curve = trainWithProgress(stage, config.simple.trials, config.simple.replay.trialsPerUpdate, [&](int n) {
      return learning::trainSimple(config.simple, s, model.reach->network, worlds, seen, n);
    });
    model.simple = s;
  } else if (stage == "causative") {
    learning::CausativeTrainerState s = learning::makeCausativeTrainerState(config.causative, seed);
    run.curve = trainWithProgress(stage, config.causative.trials, config.causative.replay.trialsPerUpdate, [&](int n) {
      return learning::trainCausative(config.causative, s, model.reach->network, worlds, seen, n);
    });
    model.causative = s;
  } else {
    throw BadInput("unknown stage '" + stage + "' (expected reach, simple or causative)");
  }
  run.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.simulatedTrials = simulated.trialCount();
  run.failedTrials = simulated.failureCount();
  run.fallbackTrials = simulated.fallbackCount();
  return run;
}

}  // namespace causact
