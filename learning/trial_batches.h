// Trials of one batch run side by side (paper Appendix: each stage's trial loop).
//
// A stage plans the trials of a batch one after another with the same network (drawing
// their locations, requests and noise from its engine in order), runs them in the world,
// then learns from their outcomes in order. With one trial per batch this is the paper's
// loop exactly; with more, the batch's trials can run on several worlds at once. Results
// depend on the batch size, never on how many worlds run it.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "learning/stage_world.h"
#include "learning/trial_record.h"

namespace causact::learning {

/// Called after each batch has been learnt from, with every record of the call so far (for
/// progress reports; it must not change the trainer's state).
using BatchDone = std::function<void(const std::vector<TrialRecord>& recordsSoFar)>;

/// Calls run(i, world) for i in [0, n), spreading the calls over `worlds` (one thread
/// each when there are several; world w takes i = w, w + k, …). `run` must place its result
/// by i, and a world must not carry anything from one call to the next, so results do not
/// depend on the number of worlds. Rethrows the first exception after every thread ended.
template <class Run>
void runOnWorlds(std::size_t n, const std::vector<StageWorld*>& worlds, Run run) {
  if (worlds.size() <= 1 || n <= 1) {
    for (std::size_t i = 0; i < n; ++i) run(i, *worlds.front());
    return;
  }
  std::mutex m;
  std::exception_ptr error;
  std::vector<std::thread> threads;
  const std::size_t k = std::min(worlds.size(), n);
  for (std::size_t w = 0; w < k; ++w)
    threads.emplace_back([&, w] {
      try {
        for (std::size_t i = w; i < n; i += k) run(i, *worlds[w]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!error) error = std::current_exception();
      }
    });
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

/// A trial loop in batches of `batch` (≥ 1) that plans trials while more() holds (checked
/// before each plan; a batch may end short when it stops holding): plan(world) plans one
/// trial on the first world (in order, with the stage's engine); act(plan, world) runs it;
/// learn(plan, result) learns from it in order and returns its record; then done(records so
/// far), if set.
template <class Plan, class Result, class MoreFn, class PlanFn, class ActFn, class LearnFn>
std::vector<TrialRecord> runTrialBatchesWhile(MoreFn more, int batch,
                                              const std::vector<StageWorld*>& worlds,
                                              PlanFn plan, ActFn act, LearnFn learn,
                                              const BatchDone& done = {}) {
  std::vector<TrialRecord> out;
  batch = std::max(1, batch);
  for (;;) {
    std::vector<Plan> plans;
    while (static_cast<int>(plans.size()) < batch && more()) plans.push_back(plan(*worlds.front()));
    if (plans.empty()) return out;
    std::vector<Result> results(plans.size());
    runOnWorlds(plans.size(), worlds,
                [&](std::size_t i, StageWorld& w) { results[i] = act(plans[i], w); });
    for (std::size_t i = 0; i < plans.size(); ++i) out.push_back(learn(plans[i], results[i]));
    if (done) done(out);
  }
}

/// A stage's trial loop in batches of `batch` (≥ 1): plan(world) plans one trial on the
/// first world (in order, with the stage's engine); act(plan, world) runs it; learn(plan,
/// result) learns from it in order and returns its record; then done(records so far), if set.
template <class Plan, class Result, class PlanFn, class ActFn, class LearnFn>
std::vector<TrialRecord> runTrialBatches(int trials, int batch,
                                         const std::vector<StageWorld*>& worlds, PlanFn plan,
                                         ActFn act, LearnFn learn, const BatchDone& done = {}) {
  int planned = 0;
  return runTrialBatchesWhile<Plan, Result>(
      [&] { return planned < trials; }, batch, worlds,
      [&](StageWorld& w) {
        ++planned;
        return plan(w);
      },
      act, learn, done);
}

}  // namespace causact::learning
