#include "studies/model_evaluation.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <random>
#include <sstream>

#include "causact/version.h"
#include "learning/causative_trainer.h"
#include "biomech/tactile_classifier.h"
#include "learning/motor_programs.h"
#include "learning/reach_trainer.h"
#include "learning/simple_trainer.h"
#include "learning/stage_world.h"
#include "learning/trial_batches.h"
#include "learning/trial_record.h"
#include "studies/cli_errors.h"
#include "studies/simulated_stage_world.h"
#include "studies/stage_training.h"
#include "studies/statistics.h"

namespace causact {

using nlohmann::json;

namespace {

constexpr double kJitter = 0.01;  ///< largest location offset of repeated trials [m]

using Task = EvaluationRun::Task;
using Row = EvaluationRun::Row;

/// Mean over locations of each location's mean trial value (success fraction, or score), per
/// set; also the per-location means (for the t-tests).
struct SetRates {
  std::map<std::string, double> bySet;
  std::map<std::string, std::vector<double>> perLocation;
  std::vector<double> allLocations;
};

/// Mean over locations of each location's mean `value` of its trials (of `request`, or all
/// if empty), per set.
template <typename Value>
SetRates calcLocationMeans(const std::vector<Row>& rows, learning::Stage stage,
                           const std::string& request, Value value) {
  std::map<std::string, std::pair<double, int>> perLoc;  // name → (sum of values, trials)
  std::map<std::string, std::string> setOf;
  for (const Row& r : rows) {
    if (r.stage != stage || (!request.empty() && r.request != request)) continue;
    auto& c = perLoc[r.where.at.name];
    c.first += value(r.record);
    c.second += 1;
    setOf[r.where.at.name] = r.where.set;
  }
  SetRates out;
  for (const auto& [name, c] : perLoc) {
    const double mean = c.first / c.second;
    out.perLocation[setOf[name]].push_back(mean);
    out.allLocations.push_back(mean);
  }
  for (const auto& [set, v] : out.perLocation) {
    double sum = 0;
    for (double x : v) sum += x;
    out.bySet[set] = sum / v.size();
  }
  return out;
}

SetRates calcRates(const std::vector<Row>& rows, learning::Stage stage,
                   const std::string& request) {
  return calcLocationMeans(rows, stage, request,
                           [](const learning::TrialRecord& t) { return t.success ? 1.0 : 0.0; });
}

/// Reach: the touch score of each trial's best touch (pads 1 > palm 0.5 > knuckles 0.3 >
/// back 0.25, 0 without touch), averaged as the rates are.
SetRates calcTouchScores(const std::vector<Row>& rows) {
  return calcLocationMeans(rows, learning::Stage::Reach, "",
                           [](const learning::TrialRecord& t) { return t.score; });
}

json ratesJson(const SetRates& r) {
  json j = json::object();
  for (const auto& [set, v] : r.bySet) j[set] = v;
  return j;
}

/// Reach: the fraction of plain reaches whose outcome was each rich class, and any of them,
/// averaged as the rates are (a plain reach should almost never give one: docs/architecture.md, "Perception of
/// effects, and what the learner keeps of the paper").
json calcPlainReachRichRates(const std::vector<Row>& rows) {
  std::vector<std::string> rich;
  for (TactileClass c : {TactileClass::Grasp, TactileClass::Slap, TactileClass::Punch})
    rich.push_back(toString(c));
  auto rateOf = [&](const std::vector<std::string>& classes) {
    return ratesJson(calcLocationMeans(rows, learning::Stage::Reach, "", [&](const learning::TrialRecord& t) {
      return std::find(classes.begin(), classes.end(), t.outcome) != classes.end() ? 1.0 : 0.0;
    }));
  };
  json j = json::object();
  for (const std::string& c : rich) j[c] = rateOf({c});
  j["any"] = rateOf(rich);
  return j;
}

json pSeenOverUnseen(const SetRates& r) {
  const auto s = r.perLocation.find("seen"), u = r.perLocation.find("unseen");
  if (s == r.perLocation.end() || u == r.perLocation.end()) return nullptr;
  return calcUnpairedTTest(s->second, u->second).pOneSided;
}

/// Where each trial of each location's cell puts the object, the same for every stage: the
/// trainers' portable jitter (the same seed gives the same placements with every standard
/// library), the first trial exact, a repeat that would leave the region at the exact spot.
/// A stage's trials so do not depend on which other stages are evaluated with it.
std::vector<std::vector<NamedLocation>> placeTrials(const std::vector<NamedLocation>& locations,
                                                    int trials, std::uint64_t seed) {
  const TableWorkspace workspace;
  std::mt19937_64 rng(seed);
  std::vector<std::vector<NamedLocation>> placements;
  for (const NamedLocation& l : locations) {
    std::vector<NamedLocation>& cell = placements.emplace_back();
    for (int k = 0; k < trials; ++k) {
      NamedLocation where = l;
      if (k > 0) {
        const learning::Location moved = learning::jitterLocation(l.at, kJitter, rng);
        if (workspace.contains(moved.x, moved.y)) where.at = moved;
      }
      cell.push_back(where);
    }
  }
  return placements;
}

std::vector<Task> planTasks(const std::vector<learning::Stage>& stages,
                            const std::vector<NamedLocation>& locations,
                            const EvaluationOptions& o) {
  const std::vector<std::vector<NamedLocation>> placements =
      placeTrials(locations, o.trials, o.seed);
  std::vector<Task> tasks;
  for (learning::Stage stage : stages)
    for (const std::vector<NamedLocation>& cell : placements)
      for (const NamedLocation& where : cell) {
        if (stage == learning::Stage::Reach) {
          tasks.push_back({stage, "reach", where, std::nullopt, std::nullopt});
        } else if (stage == learning::Stage::Simple) {
          for (auto p : {learning::SimpleProgram::Grasp, learning::SimpleProgram::Slap,
                         learning::SimpleProgram::Punch})
            tasks.push_back({stage, learning::getName(p), where, p, std::nullopt});
        } else {
          for (const auto& obj : o.causativeObjects)
            tasks.push_back({stage, obj.name, where, std::nullopt, obj});
        }
      }
  return tasks;
}

/// The failure column: the world's label ("integrator", "diverged"), "failed" for a failure
/// that came without one, "" for none.
std::string failureLabel(const learning::TrialRecord& r) {
  if (!r.failed) return "";
  return r.simulation.failure.empty() ? "failed" : learning::csvField(r.simulation.failure);
}

std::string evaluationCsv(const std::vector<Row>& rows) {
  std::ostringstream csv;
  csv.precision(17);  // enough to re-run a trial exactly
  csv << "stage,request,location,set,x,y,success,outcome,failure,score,"
      << learning::kGoalAndPerturbationColumns << ",perturbations_ended,fallback_reason\n";
  for (const Row& r : rows) {
    csv << learning::toString(r.stage) << ',' << r.request << ',' << r.where.at.name << ',' << r.where.set << ','
        << r.where.at.x << ',' << r.where.at.y << ',' << (r.record.success ? 1 : 0) << ','
        << r.record.outcome << ',' << failureLabel(r.record) << ',' << r.record.score;
    // the goal and perturbations the networks chose, so `causact trial` can re-run it
    learning::writeGoalAndPerturbation(csv, r.record);
    csv << ',' << r.record.perturbationsEnded << ','
        << learning::csvField(r.record.simulation.fallbackReason) << '\n';
  }
  return csv.str();
}

}  // namespace

std::vector<learning::Stage> trainedStages(const learning::ModelFile& model) {
  std::vector<learning::Stage> s;
  if (model.reach) s.push_back(learning::Stage::Reach);
  if (model.reach && model.simple) s.push_back(learning::Stage::Simple);
  if (model.reach && model.causative) s.push_back(learning::Stage::Causative);
  return s;
}

namespace {

/// Throws unless `options` are in range and `locations` is not empty.
void requireEvaluable(const std::vector<NamedLocation>& locations, const EvaluationOptions& o) {
  if (o.trials < 1 || o.trials > 1000) throw BadInput("--trials: must lie in [1, 1000]");
  if (o.threads < 1 || o.threads > 64) throw BadInput("--threads: must lie in [1, 64]");
  if (locations.empty()) throw BadInput("--locations: no locations to evaluate at");
}

}  // namespace

EvaluationRun::EvaluationRun(std::vector<learning::Stage> stages,
                             const std::vector<NamedLocation>& locations,
                             EvaluationOptions options)
    : stages_(std::move(stages)), options_(std::move(options)) {
  requireEvaluable(locations, options_);
  tasks_ = planTasks(stages_, locations, options_);
  rows_.resize(tasks_.size());
}

double EvaluationRun::runStage(learning::Stage stage, const learning::ModelFile& model) {
  const std::string name = learning::toString(stage);
  {
    std::lock_guard<std::mutex> hold(lock_);
    if (std::find(stages_.begin(), stages_.end(), stage) == stages_.end())
      throw BadInput("evaluation: stage '" + name + "' was not planned");
    if (std::find(ran_.begin(), ran_.end(), stage) != ran_.end())
      throw BadInput("evaluation: stage '" + name + "' already ran");
    const std::vector<learning::Stage> available = trainedStages(model);
    if (std::find(available.begin(), available.end(), stage) == available.end())
      throw BadInput("--stages: the model holds no trained '" + name + "' network");
    ran_.push_back(stage);
  }
  // this stage's planned trials, run on `threads` workers, each with its own world; each
  // result lands at its task's index (distinct stages write distinct rows)
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < tasks_.size(); ++i)
    if (tasks_[i].stage == stage) mine.push_back(i);
  const auto t0 = std::chrono::steady_clock::now();
  const SimulatedWorlds worlds(options_.threads, options_.trialSettings);
  const EvaluationOptions& o = options_;
  try {
    learning::runOnWorlds(mine.size(), worlds.pointers(), [&](std::size_t k, learning::StageWorld& world) {
      const Task& t = tasks_[mine[k]];
      learning::TrialRecord rec;
      if (t.program)
        rec = learning::runSimpleEvaluationTrial(model.reach->network, model.simple->network,
                                                 o.simpleObject, world, t.where.at, *t.program);
      else if (t.object)
        rec = learning::runCausativeEvaluationTrial(model.reach->network, model.causative->network,
                                                    model.causative->plan, *t.object, world,
                                                    t.where.at);
      else
        rec = learning::runReachEvaluationTrial(model.reach->network, o.reachObject, world, t.where.at);
      rows_[mine[k]] = {t.stage, t.request, t.where, rec};
    });
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("evaluation: ") + e.what());
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::lock_guard<std::mutex> hold(lock_);
  wallSeconds_ += wall;
  simulatedTrials_ += worlds.trialCount();
  failedTrials_ += worlds.failureCount();
  fallbackTrials_ += worlds.fallbackCount();
  return wall;
}

Evaluation EvaluationRun::finish() const {
  std::lock_guard<std::mutex> hold(lock_);
  for (learning::Stage stage : stages_)
    if (std::find(ran_.begin(), ran_.end(), stage) == ran_.end())
      throw std::logic_error(std::string("evaluation: stage '") + learning::toString(stage) +
                             "' has not run");
  const std::vector<Row>& rows = rows_;
  const EvaluationOptions& o = options_;
  const std::vector<learning::Stage>& stages = stages_;
  Evaluation out;
  out.wallSeconds = wallSeconds_;
  out.csv = evaluationCsv(rows);
  json& summary = out.summary;
  summary = {{"version", kVersion},
             {"seed", o.seed},
             {"trials_per_cell", o.trials},
             {"location_jitter_m", kJitter},
             {"simulated_trials", simulatedTrials_},
             {"failed_trials", failedTrials_},
             {"fallback_trials", fallbackTrials_}};
  json pValues = {{"reach_seen_gt_unseen", nullptr},
                  {"simple_seen_gt_unseen", nullptr},
                  {"causative_seen_gt_unseen", nullptr},
                  {"simple_vs_causative", nullptr}};
  std::map<learning::Stage, SetRates> all;
  for (learning::Stage stage : stages) {
    all[stage] = calcRates(rows, stage, "");
    json s = ratesJson(all[stage]);
    if (stage == learning::Stage::Reach) {
      s["touch_score"] = ratesJson(calcTouchScores(rows));
      s["plain_reach_rich"] = calcPlainReachRichRates(rows);
    }
    if (stage == learning::Stage::Simple) {
      json per = json::object();
      for (auto p : {learning::SimpleProgram::Grasp, learning::SimpleProgram::Slap,
                     learning::SimpleProgram::Punch})
        per[learning::getName(p)] = ratesJson(calcRates(rows, stage, learning::getName(p)));
      s["per_program"] = per;
    }
    if (stage == learning::Stage::Causative) {
      json per = json::object();
      for (const auto& obj : o.causativeObjects)
        per[obj.name] = ratesJson(calcRates(rows, stage, obj.name));
      s["per_object"] = per;
    }
    summary[learning::toString(stage)] = s;
    pValues[std::string(learning::toString(stage)) + "_seen_gt_unseen"] =
        pSeenOverUnseen(all[stage]);
  }
  using learning::Stage;
  if (all.count(Stage::Simple) && all.count(Stage::Causative))
    pValues["simple_vs_causative"] =
        calcUnpairedTTest(all[Stage::Simple].allLocations, all[Stage::Causative].allLocations)
            .pTwoSided;
  summary["p_values"] = pValues;
  return out;
}

Evaluation evaluateModel(const learning::ModelFile& model,
                         const std::vector<NamedLocation>& locations,
                         const EvaluationOptions& o) {
  const std::vector<learning::Stage> available = trainedStages(model);
  const std::vector<learning::Stage> stages = o.stages.empty() ? available : o.stages;
  EvaluationRun run(stages, locations, o);  // checks the options, locations and stage names
  // every stage is checked before any runs (runStage would refuse it only when its turn came)
  for (learning::Stage s : stages)
    if (std::find(available.begin(), available.end(), s) == available.end())
      throw BadInput(std::string("--stages: the model holds no trained '") +
                     learning::toString(s) + "' network");
  if (stages.empty()) throw BadInput("--models: the model holds no trained network");
  for (learning::Stage s : run.stages()) run.runStage(s, model);
  return run.finish();
}

}  // namespace causact
