#include "studies/stage_training.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <exception>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>

#include "learning/causative_trainer.h"
#include "learning/reach_trainer.h"
#include "learning/simple_trainer.h"
#include "studies/cli_errors.h"
#include "studies/locations.h"
#include "studies/simulated_stage_world.h"
#include "studies/stage_checkpoint.h"
#include "studies/stop_request.h"

namespace causact {

namespace {

/// Prints a stage's progress to stderr each time another 100 (or more) exploration trials
/// have been learnt from: the success rate over the trials since the last report (probes
/// included), noise, store size and wall time, and always after the stage's last batch.
/// Passed to the stage's one training call as its BatchDone, so progress reports never
/// split the trial loop; one report serves one call (it counts the call's records).
class ProgressReport {
 public:
  /// `explored`: exploration trials run before this call (a resumed stage).
  ProgressReport(learning::Stage stage, int trials, int explored = 0)
      : stage_(learning::toString(stage)), trials_(trials), explored_(explored),
        lastExplored_(explored) {}

  void operator()(const std::vector<learning::TrialRecord>& records) {
    for (std::size_t i = counted_; i < records.size(); ++i) explored_ += records[i].probe ? 0 : 1;
    counted_ = records.size();
    if (explored_ - lastExplored_ < kEvery && explored_ < trials_) return;
    const double rate = learning::calcSuccessRate(records, reported_, records.size());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    std::ostringstream line;
    line << stage_ << ": trial " << explored_ << "/" << trials_ << ", success " << rate
         << " over the last " << records.size() - reported_ << ", noise " << records.back().noise
         << ", store " << records.back().storeSize << ", " << s << " s\n";
    {
      // stages that train side by side report through one stream, a whole line at a time
      static std::mutex lineLock;
      std::lock_guard<std::mutex> lock(lineLock);
      std::cerr << line.str() << std::flush;
    }
    reported_ = records.size();
    lastExplored_ = explored_;
  }

 private:
  static constexpr int kEvery = 100;
  std::string stage_;
  int trials_;
  int explored_ = 0;            ///< exploration trials learnt from so far
  int lastExplored_ = 0;        ///< … at the last report
  std::size_t counted_ = 0;     ///< records counted in explored_
  std::size_t reported_ = 0;    ///< records reported so far
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace

void requireStagePlacementsInside(learning::Stage stage, const learning::LearnerConfig& config,
                                  const std::vector<learning::Location>& seen) {
  if (stage == learning::Stage::Simple)
    requireJitteredPlacementsInside(seen, config.simple.placementJitter, "simple.placement_jitter_m");
  if (stage == learning::Stage::Causative)
    requireJitteredPlacementsInside(seen, config.causative.placementJitter,
                                    "causative.placement_jitter_m");
}

StageRun trainStage(learning::Stage stage, const learning::LearnerConfig& config,
                    std::uint64_t seed, const std::vector<learning::Location>& seen,
                    learning::ModelFile& model, int threads, const StageResume& resume) {
  const std::string name = learning::toString(stage);
  if (stage != learning::Stage::Reach && !model.reach)
    throw BadInput("--models: stage '" + name + "' needs a trained reach network");
  if (stage != learning::Stage::Reach && seen.empty())
    throw BadInput("--locations: no location in set 'seen' to train on");
  if (threads < 1 || threads > 64) throw BadInput("--threads: must lie in [1, 64]");
  if (resume.from && resume.from->run.stage != stage)
    throw BadInput("--resume: the checkpoint is of another stage");
  const SimulatedWorlds simulated(threads, stageTrials(config));
  const std::vector<learning::StageWorld*>& worlds = simulated.pointers();
  StageRun before;  // what the checkpoint resumed from holds
  before.stage = stage;
  if (resume.from) before = resume.from->run;
  const auto t0 = std::chrono::steady_clock::now();
  // the run so far: the checkpoint's, then this call's records and counts
  auto runSoFar = [&](const std::vector<learning::TrialRecord>& records) {
    StageRun run = before;
    run.curve.insert(run.curve.end(), records.begin(), records.end());
    run.wallSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.simulatedTrials += simulated.trialCount();
    run.failedTrials += simulated.failureCount();
    run.fallbackTrials += simulated.fallbackCount();
    return run;
  };
  int savedAt = 0;  // exploration trials at the last checkpoint
  // after each batch: progress, and a checkpoint when due or when a stop was asked for
  auto batchDone = [&](auto& state, int trials, ProgressReport& progress) {
    return [&, trials, st = &state, report = &progress](
               const std::vector<learning::TrialRecord>& records) {
      auto& state = *st;
      (*report)(records);
      if (!resume.save) return;
      const bool stop = isStopRequested();
      if (!stop && state.trial - savedAt < resume.every && state.trial < trials) return;
      StageCheckpoint c;
      if (stage != learning::Stage::Reach) c.model.reach = model.reach;
      if constexpr (std::is_same_v<std::decay_t<decltype(state)>, learning::ReachTrainerState>)
        c.model.reach = state;
      if constexpr (std::is_same_v<std::decay_t<decltype(state)>, learning::SimpleTrainerState>)
        c.model.simple = state;
      if constexpr (std::is_same_v<std::decay_t<decltype(state)>, learning::CausativeTrainerState>)
        c.model.causative = state;
      c.run = runSoFar(records);
      resume.save(c);
      savedAt = state.trial;
      if (stop)
        throw StopRequested(name + " stopped after " + std::to_string(state.trial) +
                            " exploration trials");
    };
  };
  std::vector<learning::TrialRecord> records;
  if (stage == learning::Stage::Reach) {
    learning::ReachTrainerState s = resume.from ? *resume.from->model.reach
                                                : learning::makeReachTrainerState(config.reach, seed);
    savedAt = s.trial;
    ProgressReport progress(stage, config.reach.trials, s.trial);
    records = learning::trainReach(config.reach, s, worlds, config.reach.trials - s.trial,
                                   batchDone(s, config.reach.trials, progress));
    model.reach = s;
  } else if (stage == learning::Stage::Simple) {
    learning::SimpleTrainerState s = resume.from ? *resume.from->model.simple
                                                 : learning::makeSimpleTrainerState(config.simple, seed);
    savedAt = s.trial;
    ProgressReport progress(stage, config.simple.trials, s.trial);
    records = learning::trainSimple(config.simple, s, model.reach->network, worlds, seen,
                                    config.simple.trials - s.trial,
                                    batchDone(s, config.simple.trials, progress));
    model.simple = s;
  } else {
    learning::CausativeTrainerState s =
        resume.from ? *resume.from->model.causative
                    : learning::makeCausativeTrainerState(config.causative, seed);
    savedAt = s.trial;
    ProgressReport progress(stage, config.causative.trials, s.trial);
    records = learning::trainCausative(config.causative, s, model.reach->network, worlds, seen,
                                       config.causative.trials - s.trial,
                                       batchDone(s, config.causative.trials, progress));
    model.causative = s;
  }
  return runSoFar(records);
}

namespace {

/// Lowers the calling thread's scheduling priority by `niceness` (Linux: nice is per thread,
/// and the threads it starts inherit it). Best effort: a refusal leaves it as it was.
void lowerThisThreadsPriority(int niceness) {
  const auto tid = static_cast<id_t>(syscall(SYS_gettid));
  errno = 0;
  const int now = getpriority(PRIO_PROCESS, tid);
  if (errno == 0) setpriority(PRIO_PROCESS, tid, now + niceness);
}

}  // namespace

void trainStagesSideBySide(const std::vector<learning::Stage>& stages,
                           const learning::LearnerConfig& config, std::uint64_t seed,
                           const std::vector<learning::Location>& seen,
                           learning::ModelFile& model, int threads, const StageDone& done,
                           const StageTrained& then,
                           const std::function<StageResume(learning::Stage)>& resumeOf) {
  for (learning::Stage stage : stages)
    if (!learning::readsOnlyTheReachNetwork(stage))
      throw BadInput(std::string("stage '") + learning::toString(stage) +
                     "' cannot train side by side with others");
  if (!model.reach) throw BadInput("--models: side-by-side stages need a trained reach network");
  // each stage trains into its own model holding the reach network only
  std::vector<learning::ModelFile> own(stages.size());
  for (learning::ModelFile& m : own) m.reach = model.reach;
  std::mutex lock;
  std::exception_ptr error;
  std::vector<std::thread> workers;
  auto joinAll = [&] {
    for (std::thread& t : workers) t.join();
  };
  try {
    for (std::size_t i = 0; i < stages.size(); ++i)
      workers.emplace_back([&, i] {
        const learning::Stage stage = stages[i];
        // the causative stage takes longest: the others yield to it, taking the cores it
        // leaves idle while each of its batches waits for its slower trial
        const bool lead = stage == learning::Stage::Causative ||
                          std::find(stages.begin(), stages.end(), learning::Stage::Causative) ==
                              stages.end();
        if (!lead) lowerThisThreadsPriority(10);
        try {
          StageRun run = trainStage(stage, config, seed, seen, own[i], threads,
                                    resumeOf ? resumeOf(stage) : StageResume{});
          {
            std::lock_guard<std::mutex> hold(lock);
            if (stage == learning::Stage::Simple) model.simple = own[i].simple;
            if (stage == learning::Stage::Causative) model.causative = own[i].causative;
            if (done) done(run, model);
          }
          if (then) then(stage, own[i]);
        } catch (...) {
          std::lock_guard<std::mutex> hold(lock);
          if (!error) error = std::current_exception();
        }
      });
  } catch (...) {  // a thread could not start: let the started ones end first
    joinAll();
    throw;
  }
  joinAll();
  if (error) std::rethrow_exception(error);
}

}  // namespace causact
