#include "studies/evaluate_command.h"

#include <atomic>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "causact/version.h"
#include "learning/model_file.h"
#include "learning/reach_trainer.h"
#include "learning/simple_trainer.h"
#include "studies/cli_errors.h"
#include "studies/locations.h"
#include "studies/output_files.h"
#include "studies/simulated_stage_world.h"
#include "studies/statistics.h"

namespace causact {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr double kJitter = 0.01;  ///< largest location offset of repeated trials [m]

const char* programName(learning::SimpleProgram p) {
  switch (p) {
    case learning::SimpleProgram::Grasp: return "grasp";
    case learning::SimpleProgram::Slap: return "slap";
    case learning::SimpleProgram::Punch: return "punch";
  }
  return "?";
}

struct Row {
  std::string stage, request;
  NamedLocation where;
  learning::TrialRecord record;
};

/// Mean over locations of each location's success fraction, per set; also the
/// per-location fractions (for the t-tests).
struct SetRates {
  std::map<std::string, double> bySet;
  std::map<std::string, std::vector<double>> perLocation;
};

SetRates rates(const std::vector<Row>& rows, const std::string& stage, const std::string& request) {
  std::map<std::string, std::pair<int, int>> perLoc;  // name → (successes, trials)
  std::map<std::string, std::string> setOf;
  for (const Row& r : rows) {
    if (r.stage != stage || (!request.empty() && r.request != request)) continue;
    auto& c = perLoc[r.where.at.name];
    c.first += r.record.success;
    c.second += 1;
    setOf[r.where.at.name] = r.where.set;
  }
  SetRates out;
  for (const auto& [name, c] : perLoc) out.perLocation[setOf[name]].push_back(double(c.first) / c.second);
  for (const auto& [set, v] : out.perLocation) {
    double sum = 0;
    for (double x : v) sum += x;
    out.bySet[set] = sum / v.size();
  }
  return out;
}

json pSeenOverUnseen(const SetRates& r) {
  const auto s = r.perLocation.find("seen"), u = r.perLocation.find("unseen");
  if (s == r.perLocation.end() || u == r.perLocation.end()) return nullptr;
  return calcUnpairedTTest(s->second, u->second).pOneSided;
}


}  // namespace

void runEvaluate(const EvaluateRequest& req) {
  if (req.trials < 1 || req.trials > 1000) throw BadInput("--trials: must lie in [1, 1000]");
  if (req.threads < 1 || req.threads > 64) throw BadInput("--threads: must lie in [1, 64]");
  const fs::path modelPath = fs::path(req.models) / "model.causact";
  if (req.models.empty() || !fs::exists(modelPath))
    throw BadInput("--models: '" + modelPath.string() + "' does not exist");
  learning::ModelFile model;
  try {
    model = learning::loadModelFile(modelPath.string());
  } catch (const std::exception& e) {
    throw BadInput("--models: " + modelPath.string() + ": " + e.what());
  }
  std::vector<std::string> stages = req.stages;
  if (stages.empty()) {
    if (model.reach) stages.push_back("reach");
    if (model.simple) stages.push_back("simple");
  }
  for (const std::string& s : stages) {
    if (s != "reach" && s != "simple")
      throw BadInput("--stages: unknown or not yet evaluable stage '" + s + "' (reach, simple)");
    if ((s == "reach" && !model.reach) || (s == "simple" && (!model.simple || !model.reach)))
      throw BadInput("--stages: the model holds no trained '" + s + "' network");
  }
  if (stages.empty()) throw BadInput("--models: the model holds no trained network");
  std::string locPath = req.locations;
  if (locPath.empty() && fs::exists(fs::path(req.models) / "locations.csv"))
    locPath = (fs::path(req.models) / "locations.csv").string();
  const std::vector<NamedLocation> locations =
      locPath.empty() ? defaultLocations() : readLocationsCsv(locPath);
  if (req.out.empty()) throw BadInput("--out: a directory is required");
  requireFreshDirectory(req.out);

  // Every trial is planned first (locations jittered in a fixed order), then
  // run on `threads` workers, each with its own world; results land in plan
  // order, so they do not depend on the thread count.
  const TableWorkspace workspace;
  std::mt19937_64 rng(req.seed);
  std::uniform_real_distribution<double> jitter(-kJitter, kJitter);
  auto placeFor = [&](const NamedLocation& l, int k) {
    learning::Location at = l.at;
    if (k == 0) return at;
    const double dx = jitter(rng), dy = jitter(rng);
    if (workspace.contains(at.x + dx, at.y + dy)) {
      at.x += dx;
      at.y += dy;
    }
    return at;
  };
  struct Task {
    std::string stage, request;
    NamedLocation where;
    std::optional<learning::SimpleProgram> program;
  };
  std::vector<Task> tasks;
  for (const std::string& stage : stages)
    for (const NamedLocation& l : locations)
      for (int k = 0; k < req.trials; ++k) {
        if (stage == "reach") {
          tasks.push_back({stage, "reach", {placeFor(l, k), l.set}, std::nullopt});
        } else {
          for (learning::SimpleProgram p : {learning::SimpleProgram::Grasp,
                                           learning::SimpleProgram::Slap,
                                           learning::SimpleProgram::Punch})
            tasks.push_back({stage, programName(p), {placeFor(l, k), l.set}, p});
        }
      }

  std::vector<Row> rows(tasks.size());
  std::atomic<std::size_t> next{0};
  std::atomic<int> simulated{0}, failed{0};
  std::mutex errorMutex;
  std::string error;
  auto worker = [&] {
    SimulatedStageWorld world{TrialSpec{}};
    try {
      for (std::size_t i = next++; i < tasks.size(); i = next++) {
        const Task& t = tasks[i];
        const learning::TrialRecord rec =
            t.program ? learning::runSimpleEvaluationTrial(model.reach->network, model.simple->network,
                                                           "cylinder", world, t.where.at, *t.program)
                      : learning::runReachEvaluationTrial(model.reach->network, "cylinder", world,
                                                          t.where.at);
        rows[i] = {t.stage, t.request, t.where, rec};
      }
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(errorMutex);
      error = e.what();
      next = tasks.size();
    }
    simulated += world.trialCount();
    failed += world.failureCount();
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < req.threads; ++k) pool.emplace_back(worker);
  for (std::thread& th : pool) th.join();
  if (!error.empty()) throw std::runtime_error("evaluation: " + error);

  std::ostringstream csv;
  csv.precision(9);
  csv << "stage,request,location,set,x,y,success,outcome,failure,score\n";
  for (const Row& r : rows)
    csv << r.stage << ',' << r.request << ',' << r.where.at.name << ',' << r.where.set << ','
        << r.where.at.x << ',' << r.where.at.y << ',' << (r.record.success ? 1 : 0) << ','
        << r.record.outcome << ',' << (r.record.failed ? "integrator" : "") << ',' << r.record.score
        << '\n';

  json summary = {{"version", kVersion},
                  {"seed", req.seed},
                  {"models", req.models},
                  {"trials_per_cell", req.trials},
                  {"location_jitter_m", kJitter},
                  {"simulated_trials", simulated.load()},
                  {"failed_trials", failed.load()}};
  json pValues = {{"reach_seen_gt_unseen", nullptr},
                  {"simple_seen_gt_unseen", nullptr},
                  {"causative_seen_gt_unseen", nullptr},
                  {"simple_vs_causative", nullptr}};
  for (const std::string& stage : stages) {
    const SetRates all = rates(rows, stage, "");
    json s = json::object();
    for (const auto& [set, v] : all.bySet) s[set] = v;
    if (stage == "simple") {
      json per = json::object();
      for (const char* p : {"grasp", "slap", "punch"}) {
        json q = json::object();
        for (const auto& [set, v] : rates(rows, stage, p).bySet) q[set] = v;
        per[p] = q;
      }
      s["per_program"] = per;
    }
    summary[stage] = s;
    pValues[stage + "_seen_gt_unseen"] = pSeenOverUnseen(all);
  }
  summary["p_values"] = pValues;

  fs::create_directories(req.out);
  auto put = [&](const std::string& name, const std::string& text) {
    writeFileAtomically((fs::path(req.out) / name).string(), text);
  };
  put("evaluation.csv", csv.str());
  put("summary.json", summary.dump(2) + "\n");
  put("locations.csv", locationsCsv(locations));
  std::cout << summary.dump(2) << "\n";
}

}  // namespace causact
