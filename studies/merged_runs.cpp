#include "studies/merged_runs.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "studies/cli_errors.h"
#include "studies/statistics.h"

namespace causact {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

json readJson(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw BadInput("merge: cannot read '" + p.string() + "'");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw BadInput("merge: " + p.string() + ": " + e.what());
  }
}

bool isCompleteRun(const fs::path& d) {
  for (const char* f : {"summary.json", "run.json", "config.json", "models/world.json"})
    if (!fs::exists(d / f)) return false;
  return true;
}

FinishedRun readRun(const fs::path& d) {
  FinishedRun r;
  r.dir = d.string();
  r.summary = readJson(d / "summary.json");
  const json world = readJson(d / "models" / "world.json");
  try {
    r.seed = r.summary.at("seed").get<std::uint64_t>();
    r.version = r.summary.at("version").get<std::string>();
    r.worldRevision = world.at("world_revision").get<int>();
  } catch (const json::exception& e) {
    throw BadInput("merge: " + d.string() + ": summary.json or world.json lacks a key: " + e.what());
  }
  r.config = slurp(d / "config.json");
  std::string name = d.filename().string();
  const auto at = name.rfind("__seed");
  r.label = at == std::string::npos ? name : name.substr(0, at);
  return r;
}

/// The rates of one run, by key: "<stage>/<set>", "<stage>/<program or object>/<set>".
std::map<std::string, double> ratesOf(const json& summary) {
  std::map<std::string, double> rates;
  for (const char* stage : {"reach", "simple", "causative"}) {
    if (!summary.contains(stage) || !summary[stage].is_object()) continue;
    for (const auto& [key, value] : summary[stage].items()) {
      if (value.is_number()) rates[std::string(stage) + "/" + key] = value.get<double>();
      if ((key == "per_program" || key == "per_object") && value.is_object())
        for (const auto& [what, sets] : value.items())
          for (const auto& [set, rate] : sets.items())
            if (rate.is_number()) rates[std::string(stage) + "/" + what + "/" + set] = rate.get<double>();
    }
  }
  return rates;
}

/// {n, mean, sd, ci95, worst: {rate, seed}}: `v[i]` is the rate of the run of `seeds[i]`; the
/// worst is the lowest rate, of the lowest such seed.
json intervalJson(const std::vector<double>& v, const json& seeds) {
  const MeanInterval m = calcMeanInterval(v);
  const std::size_t worst = static_cast<std::size_t>(std::min_element(v.begin(), v.end()) - v.begin());
  return {{"n", m.n}, {"mean", m.mean}, {"sd", m.sd}, {"ci95", {m.low, m.high}},
          {"worst", {{"rate", v[worst]}, {"seed", seeds[worst]}}}};
}

json testJson(const TTestResult& t, bool oneSided, const json& paper) {
  return {{"t", std::isfinite(t.t) ? json(t.t) : json(nullptr)},
          {"dof", t.dof},
          {"p", oneSided ? t.pOneSided : t.pTwoSided},
          {"sided", oneSided ? "one" : "two"},
          {"paper_p", paper}};
}

}  // namespace

std::vector<FinishedRun> collectFinishedRuns(const std::vector<std::string>& dirs,
                                             std::vector<std::string>& skipped) {
  std::vector<FinishedRun> runs;
  for (const std::string& dir : dirs) {
    const fs::path d(dir);
    if (!fs::is_directory(d)) throw BadInput("merge: '" + dir + "' is not a directory");
    if (fs::exists(d / "runs.csv")) {  // a sweep
      std::vector<fs::path> inside;
      if (fs::is_directory(d / "runs"))
        for (const auto& e : fs::directory_iterator(d / "runs"))
          if (e.is_directory()) inside.push_back(e.path());
      std::sort(inside.begin(), inside.end());
      for (const fs::path& r : inside) {
        if (isCompleteRun(r))
          runs.push_back(readRun(r));
        else
          skipped.push_back(r.string());
      }
      continue;
    }
    if (!isCompleteRun(d))
      throw BadInput("merge: '" + dir + "' is neither a sweep (runs.csv) nor a complete curriculum "
                     "(summary.json, run.json, config.json, models/world.json)");
    runs.push_back(readRun(d));
  }
  if (runs.empty()) throw BadInput("merge: no complete run in the directories given");
  return runs;
}

void requireOneWorld(const std::vector<FinishedRun>& runs, bool allowMixed) {
  if (allowMixed) return;
  for (const FinishedRun& r : runs) {
    if (r.worldRevision != runs.front().worldRevision)
      throw BadInput("merge: " + r.dir + " is of world revision " + std::to_string(r.worldRevision) +
                     ", " + runs.front().dir + " of " + std::to_string(runs.front().worldRevision) +
                     " (--allow-mixed to merge them anyway)");
    if (r.version != runs.front().version)
      throw BadInput("merge: " + r.dir + " was made by " + r.version + ", " + runs.front().dir +
                     " by " + runs.front().version + " (--allow-mixed to merge them anyway)");
  }
}

json mergeRuns(const std::vector<FinishedRun>& runs) {
  // configurations in order of first appearance
  std::vector<std::string> configs;
  for (const FinishedRun& r : runs)
    if (std::find(configs.begin(), configs.end(), r.config) == configs.end()) configs.push_back(r.config);
  json groups = json::array();
  for (std::size_t g = 0; g < configs.size(); ++g) {
    std::vector<const FinishedRun*> members;
    for (const FinishedRun& r : runs)
      if (r.config == configs[g]) members.push_back(&r);
    std::sort(members.begin(), members.end(), [](const FinishedRun* a, const FinishedRun* b) {
      return a->seed != b->seed ? a->seed < b->seed : a->dir < b->dir;
    });
    std::map<std::string, std::vector<double>> values;
    json seeds = json::array(), dirs = json::array();
    for (const FinishedRun* r : members) {
      seeds.push_back(r->seed);
      dirs.push_back(r->dir);
      for (const auto& [key, v] : ratesOf(r->summary)) values[key].push_back(v);
    }
    json rates = json::object();
    for (const auto& [key, v] : values)
      if (v.size() == members.size()) rates[key] = intervalJson(v, seeds);  // keys every run has
    json tests = json::object();
    const std::map<std::string, double> paperSeenUnseen{{"simple", 0.016}, {"causative", 0.001}};
    for (const char* stage : {"reach", "simple", "causative"}) {
      const auto seen = values.find(std::string(stage) + "/seen");
      const auto unseen = values.find(std::string(stage) + "/unseen");
      if (seen == values.end() || unseen == values.end() || seen->second.size() != members.size() ||
          unseen->second.size() != members.size())
        continue;
      const auto paper = paperSeenUnseen.find(stage);
      tests[std::string(stage) + "_seen_gt_unseen"] =
          testJson(calcPairedTTest(seen->second, unseen->second), true,
                   paper == paperSeenUnseen.end() ? json(nullptr) : json(paper->second));
    }
    auto overall = [&](const char* stage) {
      std::vector<double> v;
      const auto& s = values[std::string(stage) + "/seen"];
      const auto& u = values[std::string(stage) + "/unseen"];
      for (std::size_t i = 0; i < s.size() && i < u.size(); ++i) v.push_back(0.5 * (s[i] + u[i]));
      return v;
    };
    const std::vector<double> simple = overall("simple"), causative = overall("causative");
    if (simple.size() == members.size() && causative.size() == members.size() && !simple.empty())
      tests["simple_vs_causative"] = testJson(calcPairedTTest(simple, causative), false, 0.04);
    groups.push_back({{"label", members.front()->label},
                      {"runs", members.size()},
                      {"seeds", seeds},
                      {"dirs", dirs},
                      {"version", members.front()->version},
                      {"world_revision", members.front()->worldRevision},
                      {"config", json::parse(configs[g])},
                      {"rates", rates},
                      {"tests", tests}});
  }
  return {{"configurations", groups},
          {"paper_figure7", {{"simple", {{"seen", 0.8625}, {"unseen", 0.812}}},
                             {"causative", {{"seen", 0.867}, {"unseen", 0.838}}}}},
          {"tests_note",
           "paired t-tests over seeds of the per-seed rates (mean over locations); simple vs "
           "causative on the mean of the seen and unseen rates; the paper's p-values come from "
           "unpaired t-tests over the locations of its single run"}};
}

std::string mergedCsv(const json& merged) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "configuration,key,n,mean,sd,ci95_low,ci95_high,worst,worst_seed\n";
  for (const json& g : merged["configurations"])
    for (const auto& [key, r] : g["rates"].items())
      csv << g["label"].get<std::string>() << ',' << key << ',' << r["n"].get<int>() << ','
          << r["mean"].get<double>() << ',' << r["sd"].get<double>() << ','
          << r["ci95"][0].get<double>() << ',' << r["ci95"][1].get<double>() << ','
          << r["worst"]["rate"].get<double>() << ',' << r["worst"]["seed"].get<std::uint64_t>() << '\n';
  return csv.str();
}

}  // namespace causact
