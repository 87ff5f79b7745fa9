#include "studies/sweep_plan.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "studies/cli_errors.h"
#include "studies/learner_config_json.h"
#include "studies/shell_quote.h"

namespace causact {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::uint64_t parseSeed(const std::string& s) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 19)
    throw BadInput("--seeds: '" + s + "' is not a seed (a whole number below 10^19)");
  return std::stoull(s);
}

/// Letters, digits, '.', '-' and '_' kept; anything else becomes '_'.
std::string safeName(const std::string& s) {
  std::string out;
  for (char c : s)
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' ? c : '_';
  return out;
}

/// A value's JSON: numbers and true/false as they are, anything else as a string.
std::string valueJson(const std::string& v) {
  try {
    const json j = json::parse(v);
    if (j.is_number() || j.is_boolean() || j.is_string()) return j.dump();
  } catch (const json::exception&) {
  }
  return json(v).dump();
}

}  // namespace

std::vector<std::uint64_t> parseSeedList(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::istringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    const auto dash = part.find('-');
    std::uint64_t a, b;
    if (dash == std::string::npos) {
      a = b = parseSeed(part);
    } else {
      a = parseSeed(part.substr(0, dash));
      b = parseSeed(part.substr(dash + 1));
      if (b < a) throw BadInput("--seeds: '" + part + "' runs backwards");
      if (b - a >= 100000) throw BadInput("--seeds: '" + part + "' holds more than 100000 seeds");
    }
    for (std::uint64_t s = a;; ++s) {
      if (std::find(seeds.begin(), seeds.end(), s) == seeds.end()) seeds.push_back(s);
      if (s == b) break;
    }
  }
  if (seeds.empty()) throw BadInput("--seeds: no seed given");
  return seeds;
}

SweptParameter parseSweptParameter(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw BadInput("--set: '" + text + "' is not KEY=V1,V2,…");
  SweptParameter p;
  p.key = text.substr(0, eq);
  if (p.key.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_.") != std::string::npos ||
      p.key.front() == '.' || p.key.back() == '.')
    throw BadInput("--set: '" + p.key + "' is not a dotted configuration key");
  std::istringstream in(text.substr(eq + 1));
  for (std::string v; std::getline(in, v, ',');) {
    if (v.empty()) throw BadInput("--set: an empty value in '" + text + "'");
    p.values.push_back(valueJson(v));
  }
  return p;
}

std::vector<SweepRun> planSweep(const SweepRequest& r,
                                std::vector<std::pair<std::string, std::string>>& configFiles) {
  if (r.out.empty()) throw BadInput("--out: a directory is required");
  if (r.seeds.empty()) throw BadInput("--seeds: no seed given");
  if (r.configs.empty()) throw BadInput("--config: no configuration given");
  const fs::path out = fs::absolute(r.out);
  std::vector<SweepRun> runs;
  configFiles.clear();
  for (const std::string& config : r.configs) {
    const bool isFile = !findLearnerPreset(config);
    const std::string base = isFile ? fs::absolute(config).string() : config;
    resolveLearnerConfig(base);  // checks it (BadInput names --config)
    json baseJson;
    if (isFile) {
      std::ifstream in(base);
      baseJson = json::parse(in);  // resolveLearnerConfig parsed it already
    } else {
      baseJson = {{"preset", config}};
    }
    const std::string label = safeName(isFile ? fs::path(config).stem().string() : config);
    // every combination of the swept values, the last parameter fastest
    std::vector<std::size_t> pick(r.parameters.size(), 0);
    while (true) {
      std::vector<std::pair<std::string, std::string>> settings;
      std::string configFile = base, name = label;
      if (!r.parameters.empty()) {
        json derived = baseJson;
        for (std::size_t k = 0; k < r.parameters.size(); ++k) {
          const SweptParameter& p = r.parameters[k];
          const std::string& v = p.values[pick[k]];
          settings.emplace_back(p.key, v);
          json* at = &derived;
          std::istringstream path(p.key);
          std::vector<std::string> parts;
          for (std::string part; std::getline(path, part, '.');) parts.push_back(part);
          for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
            if (!(*at)[parts[i]].is_object()) (*at)[parts[i]] = json::object();
            at = &(*at)[parts[i]];
          }
          (*at)[parts.back()] = json::parse(v);
          name += "__" + safeName(p.key + "=" + json::parse(v).dump());
        }
        configFile = (out / "configs" / (name + ".json")).string();
        resolveLearnerConfigJson(derived, name);  // the swept values checked as a file's would be
        configFiles.emplace_back(configFile, derived.dump(2) + "\n");
      }
      for (std::uint64_t seed : r.seeds) {
        SweepRun run;
        run.index = static_cast<int>(runs.size());
        run.name = name + "__seed" + std::to_string(seed);
        run.config = config;
        run.configFile = configFile;
        run.settings = settings;
        run.seed = seed;
        run.dir = (out / "runs" / run.name).string();
        const std::string dir = shellQuote(run.dir);
        // a run stopped midway left DIR.incomplete (staged_directory.h): it is resumed; if
        // the resume is refused (exit 2: another build made it), it is started again
        const std::string binary = shellQuote(r.binary);
        const std::string incomplete = shellQuote(run.dir + ".incomplete");
        const std::string threads = " --threads " + std::to_string(r.threads);
        const std::string fresh =
            "rm -rf " + dir + " " + incomplete + " && " + binary + " curriculum --config " +
            shellQuote(configFile) + " --seed " + std::to_string(seed) + threads +
            (r.trials > 0 ? " --trials " + std::to_string(r.trials) : std::string()) +
            " --out " + dir;
        run.command = "[ -f " + shellQuote(run.dir + "/run.json") + " ] || { if [ -d " +
                      incomplete + " ]; then " + binary + " curriculum --resume " + dir +
                      threads + "; rc=$?; else rc=2; fi; if [ $rc -eq 2 ]; then " + fresh +
                      "; else [ $rc -eq 0 ]; fi; } > " + shellQuote(run.dir + ".log") + " 2>&1";
        runs.push_back(std::move(run));
      }
      // next combination
      std::size_t k = r.parameters.size();
      while (k > 0 && ++pick[k - 1] == r.parameters[k - 1].values.size()) pick[--k] = 0;
      if (k == 0) break;
    }
  }
  return runs;
}

std::string runsCsv(const std::vector<SweepRun>& runs, const std::vector<SweptParameter>& parameters) {
  std::ostringstream csv;
  csv << "index,name,config";
  for (const SweptParameter& p : parameters) csv << ',' << p.key;
  csv << ",seed,dir\n";
  for (const SweepRun& r : runs) {
    csv << r.index << ',' << r.name << ',' << r.config;
    for (const auto& [key, value] : r.settings) csv << ',' << value;
    csv << ',' << r.seed << ',' << r.dir << '\n';
  }
  return csv.str();
}

}  // namespace causact
