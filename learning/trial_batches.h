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
#include <optional>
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

/// The loop of runTrialBatches with one trial per batch (the paper's loop), with the next
/// trial run alongside on a second world: it is planned as if the current trial logged
/// nothing. If learning from the current trial leaves `state` as it was (compared with ==:
/// nothing was logged), that plan is the one the loop would have made next, and its result
/// is kept; otherwise it is dropped and the trial planned again from the state that learnt.
/// `plan` and `learn` must act on `state` only. The records and the final state are those
/// of runTrialBatches(trials, 1, …) exactly; worlds beyond the second are not used.
template <class Plan, class Result, class State, class PlanFn, class ActFn, class LearnFn>
std::vector<TrialRecord> runTrialsSpeculating(int trials, State& state,
                                              const std::vector<StageWorld*>& worlds,
                                              PlanFn plan, ActFn act, LearnFn learn,
                                              const BatchDone& done = {}) {
  if (worlds.size() < 2) return runTrialBatches<Plan, Result>(trials, 1, worlds, plan, act, learn, done);
  std::vector<TrialRecord> out;
  int planned = 0;
  while (planned < trials) {
    const Plan current = plan(*worlds.front());
    ++planned;
    std::optional<State> afterCurrentPlan;
    std::optional<Plan> next;
    if (planned < trials) {
      afterCurrentPlan = state;
      next = plan(*worlds.front());
    }
    Result results[2];
    runOnWorlds(next ? 2 : 1, worlds, [&](std::size_t i, StageWorld& w) {
      results[i] = act(i == 0 ? current : *next, w);
    });
    if (!next) {
      out.push_back(learn(current, results[0]));
      if (done) done(out);
      continue;
    }
    State afterNextPlan = std::move(state);
    state = *afterCurrentPlan;
    out.push_back(learn(current, results[0]));
    if (done) done(out);
    if (state == *afterCurrentPlan) {  // nothing learnt: `next` is the loop's next plan
      state = std::move(afterNextPlan);
      ++planned;
      out.push_back(learn(*next, results[1]));
      if (done) done(out);
    }
  }
  return out;
}

}  // namespace causact::learning
