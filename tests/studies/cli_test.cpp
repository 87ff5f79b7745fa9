// The causact command line: describe's contract, scene output, bad input → exit 2.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "biomech/retina/png_writer.h"
#include "biomech/tactile_classifier.h"
#include "learning/model_file.h"
#include "tests/csv_cells.h"

namespace {

namespace fs = std::filesystem;

/// The cells of every line of a CSV file, header first.
std::vector<std::vector<std::string>> readCsvRows(const fs::path& p) {
  std::ifstream f(p);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(f, line);) {
    rows.push_back(causact::testing::splitCsvLine(line));
  }
  return rows;
}

struct CommandResult {
  int code;
  std::string out;
};

/// Runs the causact binary with `args`; captures stdout, and stderr too if `withStderr`
/// (discarded otherwise).
CommandResult causact(const std::string& args, bool withStderr = false) {
  const std::string cmd =
      std::string(CAUSACT_BINARY) + " " + args + (withStderr ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// A new empty directory under the system's temporary directory, named for the test and
/// this process, so two runs of the suite at once do not share it; removed at exit.
fs::path freshDir(const std::string& name) {
  static std::vector<fs::path> made;
  if (made.empty())
    std::atexit([] {
      std::error_code ignored;
      for (const fs::path& d : made) fs::remove_all(d, ignored);
    });
  const fs::path dir = fs::temp_directory_path() /
                       ("causact_cli_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  made.push_back(dir);
  return dir;
}

TEST(Cli, DescribeJsonHasTheContractKeys) {
  const CommandResult r = causact("describe --json");
  ASSERT_EQ(r.code, 0);
  const auto m = nlohmann::json::parse(r.out);
  EXPECT_EQ(m["arm"]["actuated_dofs"], 3);
  EXPECT_GE(m["hand"]["passive_dofs"].get<int>(), 2 + 2 * 3);
  ASSERT_TRUE(m["hand"]["taxels"].is_object());
  for (const char* pad : {"thumb_pad", "index_pad", "middle_pad"})
    EXPECT_GE(m["hand"]["taxels"][pad].get<int>(), 4) << pad;
  EXPECT_TRUE(m["hand"]["taxels"].contains("palm"));
  ASSERT_EQ(m["objects"].size(), 4u);
  for (const auto& o : m["objects"]) {
    if (o["name"] == "cylinder") {
      EXPECT_TRUE(o["event"].is_null());
    }
    if (o["name"] == "lever") {
      EXPECT_EQ(o["event"], "bend");
    }
    if (o["name"] == "door") {
      EXPECT_EQ(o["event"], "open");
    }
    if (o["name"] == "plates") {
      EXPECT_EQ(o["event"], "squash");
    }
  }
  EXPECT_EQ(m["eye"]["position"].size(), 3u);
  EXPECT_GT(m["eye"]["fov_y_deg"].get<double>(), 0.0);
}

TEST(Cli, SceneWritesAPictureAndSidecar) {
  const fs::path dir = freshDir("scene");
  const fs::path png = dir / "s.png";
  const CommandResult r = causact("scene --out " + png.string() + " --object door --at 0.35,0.1 --size 200,150");
  ASSERT_EQ(r.code, 0);
  const causact::RgbImage img = causact::readPng(png.string());
  EXPECT_EQ(img.width, 200);
  EXPECT_EQ(img.height, 150);
  std::ifstream side(png.string() + ".json");
  const auto j = nlohmann::json::parse(side);
  EXPECT_EQ(j["object"], "door");
  EXPECT_TRUE(j.contains("version"));
  // never clobbered without --overwrite
  EXPECT_EQ(causact("scene --out " + png.string()).code, 2);
  EXPECT_EQ(causact("scene --out " + png.string() + " --overwrite --size 64,48").code, 0);
}

// The dynamics figure of a perturbed door trial: a large picture in many colours, never
// clobbered; a missing or malformed trial directory is refused before anything is written.
/// Distinct colours of a PNG.
std::size_t countColours(const fs::path& png) {
  const causact::RgbImage img = causact::readPng(png.string());
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 2 < img.rgb.size(); i += 3)
    colours.insert(img.rgb[i] << 16 | img.rgb[i + 1] << 8 | img.rgb[i + 2]);
  return colours.size();
}

TEST(Cli, PlotTrialDrawsTheDynamicsFigureAndRefusesBadDirectories) {
  const fs::path dir = freshDir("plot");
  const fs::path trial = dir / "t";
  ASSERT_EQ(causact("trial --object door --at 0.4,0.05 --goal 0.1,1.2,1.3 --duration 0.6 "
                    "--perturb '0.3,0,0;0,0.3,0' --out " + trial.string())
                .code,
            0);
  const fs::path png = dir / "t.png";
  ASSERT_EQ(causact("plot trial " + trial.string() + " --out " + png.string()).code, 0);
  const causact::RgbImage img = causact::readPng(png.string());
  EXPECT_GT(img.width, 1000);
  EXPECT_GT(img.height, 1000);
  EXPECT_GT(countColours(png), 200u);
  EXPECT_FALSE(fs::exists(dir / "t.partial.png"));
  EXPECT_EQ(causact("plot trial " + trial.string() + " --out " + png.string()).code, 2);
  // a malformed copy: the time series cut inside its header
  const fs::path bad = dir / "bad";
  fs::create_directories(bad);
  fs::copy_file(trial / "trial.json", bad / "trial.json");
  std::ofstream(bad / "timeseries.csv") << "t,phase,q1\n0,0\n";
  const fs::path out = dir / "none.png";
  for (const std::string& args : std::vector<std::string>{
           "plot trial " + (dir / "nowhere").string() + " --out " + out.string(),
           "plot trial " + bad.string() + " --out " + out.string(),
           "plot trial " + trial.string() + " --out " + (dir / "no" / "x.png").string(),
           "plot trial " + trial.string() + " --out " + (dir / "x.jpg").string(), "plot"})
    EXPECT_EQ(causact(args).code, 2) << args;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir / "x.jpg"));

  // the filmstrip of the same trial: frames tiled, no scratch left behind
  const fs::path film = dir / "film.png";
  ASSERT_EQ(causact("filmstrip --trial " + trial.string() + " --frames 4 --size 160,120 --out " +
                    film.string())
                .code,
            0);
  const causact::RgbImage strip = causact::readPng(film.string());
  EXPECT_GE(strip.width, 4 * 160);
  EXPECT_GT(countColours(film), 200u);
  EXPECT_FALSE(fs::exists(dir / "film.frames.partial"));
  EXPECT_FALSE(fs::exists(dir / "film.partial.png"));
  const fs::path noFilm = dir / "nofilm.png";
  for (const std::string& args : std::vector<std::string>{
           "filmstrip --trial " + (dir / "nowhere").string() + " --out " + noFilm.string(),
           "filmstrip --trial " + bad.string() + " --out " + noFilm.string(),
           "filmstrip --trial " + trial.string() + " --frames 1 --out " + noFilm.string(),
           "filmstrip --trial " + trial.string() + " --view under --out " + noFilm.string(),
           "filmstrip --trial " + trial.string() + " --out " + film.string()})
    EXPECT_EQ(causact(args).code, 2) << args;
  EXPECT_FALSE(fs::exists(noFilm));
}

TEST(Cli, SceneDrawsARecordedTrialAtTheSampleAsked) {
  const fs::path dir = freshDir("scene_trial");
  const fs::path trial = dir / "trial";
  ASSERT_EQ(causact("trial --at 0.34,0 --goal=-0.255,1.5,1.43 --duration 0.3 --out " + trial.string()).code, 0);
  // the record's row nearest 0.101 s: t = 0.1
  std::ifstream csv(trial / "timeseries.csv");
  std::string header, line, row;
  std::getline(csv, header);
  while (std::getline(csv, line))
    if (line.rfind("0.1,", 0) == 0) row = line;
  ASSERT_FALSE(row.empty());
  std::vector<double> cells;
  std::stringstream ss(row);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(std::stod(c));
  const fs::path png = dir / "top.png";
  const CommandResult r = causact("scene --trial " + trial.string() + " --time 0.101 --view top --size 120,90 --out " + png.string());
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(causact::readPng(png.string()).width, 120);
  std::ifstream side(png.string() + ".json");
  const auto j = nlohmann::json::parse(side);
  EXPECT_EQ(j["object"], "cylinder");
  EXPECT_DOUBLE_EQ(j["time_s"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j["at_m"][0].get<double>(), 0.34);
  // arm (columns q1..q3 after t, phase) and hand (wrist_flexion onward) as recorded
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(j["arm_rad"][k].get<double>(), cells[2 + k], 1e-12);
  const std::vector<std::string> names = causact::testing::splitCsvLine(header);
  const std::size_t wrist =
      std::find(names.begin(), names.end(), "wrist_flexion") - names.begin();
  ASSERT_EQ(wrist, 29u);  // t, phase, 7 × 3 joint columns, hand_xyz, object_hxyz
  ASSERT_EQ(j["hand_rad"].size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) EXPECT_NEAR(j["hand_rad"][k].get<double>(), cells[wrist + k], 1e-12);
  EXPECT_EQ(j["object_q"].get<double>(), 0.0);  // the cylinder has no coordinate
  // the posture comes from the record, not from flags; times outside it are refused
  const std::string base = "scene --trial " + trial.string() + " --out " + (dir / "x.png").string();
  EXPECT_EQ(causact(base + " --arm 0,1,1").code, 2);
  EXPECT_EQ(causact(base + " --object door").code, 2);
  EXPECT_EQ(causact(base + " --time 5").code, 2);
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

// An articulated object is posed from the record's object_q: a lever record whose last
// sample is rewritten to a 0.5 rad bend is drawn differently from the record as it was.
TEST(Cli, SceneOfATrialPosesTheRecordedObject) {
  const fs::path dir = freshDir("scene_lever");
  const fs::path trial = dir / "trial";
  ASSERT_EQ(causact("trial --object lever --at 0.34,0 --goal=-0.255,1.5,1.43 --duration 0.05 --out " +
                    trial.string()).code, 0);
  const auto draw = [&](const std::string& name) {
    const fs::path png = dir / name;
    EXPECT_EQ(causact("scene --trial " + trial.string() + " --view side --size 160,120 --out " +
                      png.string()).code, 0);
    std::ifstream side(png.string() + ".json");
    return std::make_pair(causact::readPng(png.string()), nlohmann::json::parse(side));
  };
  const auto [asRecorded, asRecordedSide] = draw("rest.png");
  EXPECT_NEAR(asRecordedSide["object_q"].get<double>(), 0.0, 1e-3);  // the hand is far away

  // rewrite the last row's object_q (the column named so) to 0.5 rad
  std::vector<std::vector<std::string>> rows = readCsvRows(trial / "timeseries.csv");
  const std::vector<std::string>& header = rows.front();
  const auto qColumn = std::find(header.begin(), header.end(), "object_q") - header.begin();
  ASSERT_LT(qColumn, static_cast<long>(header.size()));
  rows.back()[qColumn] = "0.5";
  {
    std::ofstream out(trial / "timeseries.csv");
    for (const std::vector<std::string>& cells : rows) {
      for (std::size_t k = 0; k < cells.size(); ++k) out << (k ? "," : "") << cells[k];
      out << '\n';
    }
  }
  const auto [bent, bentSide] = draw("bent.png");
  EXPECT_DOUBLE_EQ(bentSide["object_q"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(bentSide["arm_rad"][0].get<double>(), asRecordedSide["arm_rad"][0].get<double>());
  ASSERT_EQ(bent.rgb.size(), asRecorded.rgb.size());
  int changed = 0;
  for (std::size_t k = 0; k < bent.rgb.size(); ++k) changed += bent.rgb[k] != asRecorded.rgb[k];
  EXPECT_GT(changed, 100);  // the bar moved in the picture
}

TEST(Cli, BadInputExitsTwoAndWritesNothing) {
  const fs::path dir = freshDir("bad");
  const std::string out = (dir / "x.png").string();
  for (const std::string& args : std::vector<std::string>{"scene --out " + out + " --object banana", "scene --out " + out + " --at 2,0",
        "scene --out " + out + " --at 0.3", "scene --out " + out + " --at 0.3,abc",
        "scene --out " + out + " --view under", "scene --out " + out + " --arm 9,0,0",
        "scene --out " + out + " --time 0.5", "scene --out " + out + " --trial " + (dir / "nowhere").string(),
        "scene --out " + (dir / "missing" / "x.png").string(), "scene", "describe --bogus",
        "frobnicate", "bench --training-trials 1 --models " + (dir / "nowhere").string(),
        "trial --goal 0,1,1 --integrator euler --out " + (dir / "t1").string(),
        "trial --goal 0,1,1 --fallback euler --out " + (dir / "t2").string()}) {
    EXPECT_EQ(causact(args).code, 2) << args;
  }
  const auto fallback =
      causact("trial --goal 0,1,1 --fallback euler --out " + (dir / "t3").string(), true);
  EXPECT_NE(fallback.out.find("--fallback: euler not in {cvode,cpodes,rkmerson,none}"),
            std::string::npos)
      << fallback.out;
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(Cli, TrialJsonNamesTheIntegratorAndItsFallback) {
  const fs::path dir = freshDir("trial_integrator");
  const std::string base = "trial --at 0.34,0 --goal=-0.255,1.5,1.43 --duration 0.05 --out ";
  ASSERT_EQ(causact(base + (dir / "default").string()).code, 0);
  ASSERT_EQ(causact(base + (dir / "none").string() + " --integrator rkmerson --fallback none").code, 0);
  auto read = [&](const std::string& name) {
    std::ifstream f(dir / name / "trial.json");
    return nlohmann::json::parse(f);
  };
  const auto byDefault = read("default"), alone = read("none");
  EXPECT_EQ(byDefault["spec"]["integrator"]["kind"], "cvode");
  EXPECT_EQ(byDefault["spec"]["integrator"]["fallback"], "rkmerson");
  EXPECT_EQ(byDefault["spec"]["integrator"]["max_rhs_evaluations"], 100000);
  EXPECT_EQ(byDefault["outcome"]["integrator"], "cvode");  // a healthy trial: no fallback
  EXPECT_TRUE(byDefault["outcome"]["fallback_reason"].is_null());
  EXPECT_EQ(alone["spec"]["integrator"]["kind"], "rkmerson");
  EXPECT_TRUE(alone["spec"]["integrator"]["fallback"].is_null());
  EXPECT_EQ(alone["outcome"]["integrator"], "rkmerson");
}

std::size_t countLines(const fs::path& p) {
  std::ifstream f(p);
  std::size_t n = 0;
  std::string line;
  while (std::getline(f, line)) ++n;
  return n;
}

TEST(Cli, SmokeTrainingOfReachThenSimpleWritesSelfContainedModels) {
  const fs::path dir = freshDir("train");
  const fs::path reach = dir / "reach", simple = dir / "simple";
  ASSERT_EQ(causact("train reach --config smoke --seed 5 --out " + reach.string()).code, 0);
  const auto r = causact::learning::loadModelFile((reach / "model.causact").string());
  EXPECT_TRUE(r.reach.has_value());
  EXPECT_FALSE(r.simple.has_value());
  EXPECT_EQ(countLines(reach / "learning_reach.csv"), 1u + 12u);  // header + smoke trials
  EXPECT_TRUE(fs::exists(reach / "world.json"));
  std::ifstream runFile(reach / "run.json");
  const auto run = nlohmann::json::parse(runFile);
  EXPECT_EQ(run["seed"], 5);
  EXPECT_EQ(run["stage"], "reach");
  EXPECT_TRUE(run.contains("version"));

  ASSERT_EQ(causact("train simple --config smoke --seed 5 --models " + reach.string() + " --out " +
                    simple.string())
                .code,
            0);
  const auto s = causact::learning::loadModelFile((simple / "model.causact").string());
  ASSERT_TRUE(s.reach.has_value());  // self-contained: the reach network travels along
  EXPECT_TRUE(*s.reach == *r.reach);
  EXPECT_TRUE(s.simple.has_value());
  EXPECT_EQ(countLines(simple / "learning_simple.csv"), 1u + 12u);

  // evaluation of both stages at every location of the built-in sets
  const fs::path eval = dir / "eval";
  ASSERT_EQ(causact("evaluate --models " + simple.string() + " --out " + eval.string()).code, 0);
  std::ifstream summaryFile(eval / "summary.json");
  const auto summary = nlohmann::json::parse(summaryFile);
  for (const char* stage : {"reach", "simple"})
    for (const char* set : {"seen", "unseen"}) {
      ASSERT_TRUE(summary[stage].contains(set)) << stage << " " << set;
      const double v = summary[stage][set].get<double>();
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 1.0);
    }
  for (const char* p : {"grasp", "slap", "punch"}) EXPECT_TRUE(summary["simple"]["per_program"].contains(p));
  EXPECT_TRUE(summary["p_values"].contains("reach_seen_gt_unseen"));
  EXPECT_EQ(summary["trials_per_cell"], 1);
  // the reach touch score per set is the mean of the reach rows' scores (one per location)
  {
    const auto csvRows = readCsvRows(eval / "evaluation.csv");
    std::map<std::string, std::pair<double, int>> bySet;
    for (std::size_t i = 1; i < csvRows.size(); ++i) {
      const auto& f = csvRows[i];
      if (f.at(0) != "reach") continue;
      bySet[f.at(3)].first += std::stod(f.at(9));
      bySet[f.at(3)].second += 1;
    }
    ASSERT_EQ(bySet.size(), 2u);
    for (const auto& [set, s] : bySet)
      EXPECT_NEAR(summary["reach"]["touch_score"][set].get<double>(), s.first / s.second, 1e-12) << set;
    // and the plain reaches' rich classes per set are the fractions of reach rows with that
    // outcome (column 7), which is touch, none, failed or the class
    for (const char* c : {"grasp", "slap", "punch", "any"})
      for (const auto& [set, s] : bySet) {
        int n = 0, k = 0;
        for (std::size_t i = 1; i < csvRows.size(); ++i) {
          const auto& f = csvRows[i];
          if (f.at(0) != "reach" || f.at(3) != set) continue;
          const std::string& o = f.at(7);
          EXPECT_TRUE(o == "touch" || o == "none" || o == "failed" || o == "grasp" ||
                      o == "slap" || o == "punch") << o;
          ++n;
          k += (o == c || (std::string(c) == "any" && (o == "grasp" || o == "slap" || o == "punch")));
        }
        EXPECT_NEAR(summary["reach"]["plain_reach_rich"][c][set].get<double>(), double(k) / n, 1e-12)
            << c << " " << set;
      }
  }
  const std::size_t nLocations = countLines(simple / "locations.csv") - 1;
  EXPECT_EQ(countLines(eval / "evaluation.csv"), 1 + nLocations * (1 + 3));
  // a row holds the goal and perturbation the networks chose: `causact trial` re-runs it
  {
    std::ifstream csv(eval / "evaluation.csv");
    std::string header, line;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("stage,request,location,set,x,y,success,outcome,failure,score,goal_az,"
                           "goal_pitch,goal_elbow,delta1_az,delta1_pitch,delta1_elbow,delta2_az,",
                           0),
              0u);
    EXPECT_NE(header.find(",delta2_elbow,perturbations_ended,fallback_reason"), std::string::npos) << header;
    int rerun = 0;
    while (std::getline(csv, line) && rerun < 2) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
      if (f[0] != "simple") continue;
      ASSERT_GE(f.size(), 16u) << line;
      const fs::path trial = dir / ("rerun" + std::to_string(rerun++));
      ASSERT_EQ(causact("trial --object cylinder --at " + f[4] + "," + f[5] + " --goal=" + f[10] +
                        "," + f[11] + "," + f[12] + " --perturb=" + f[13] + "," + f[14] + "," +
                        f[15] + " --out " + trial.string())
                    .code,
                0);
      std::ifstream t(trial / "trial.json");
      const auto outcome = nlohmann::json::parse(t)["outcome"];
      const std::string cls = outcome["tactile"]["class"];
      EXPECT_EQ(cls, f[7]) << line;
      EXPECT_NEAR(outcome["tactile"]["score"].get<double>(), std::stod(f[9]), 1e-9) << line;
      // the time series names each region twice: any contact, then the target alone
      const auto series = readCsvRows(trial / "timeseries.csv");
      ASSERT_FALSE(series.empty());
      std::vector<std::string> any, onObject;
      for (const std::string& c : series.front()) {
        if (c.rfind("force_", 0) == 0) any.push_back(c.substr(6));
        if (c.rfind("object_force_", 0) == 0) onObject.push_back(c.substr(13));
      }
      EXPECT_FALSE(any.empty());
      EXPECT_EQ(any, onObject);
    }
    EXPECT_EQ(rerun, 2);
  }
  EXPECT_EQ(causact("evaluate --models " + simple.string() + " --out " + eval.string()).code, 2);
  // results do not depend on the thread count
  const fs::path eval2 = dir / "eval2";
  ASSERT_EQ(causact("evaluate --threads 2 --models " + simple.string() + " --out " + eval2.string()).code, 0);
  auto slurp = [](const fs::path& p) {
    std::ifstream f(p);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  EXPECT_EQ(slurp(eval / "evaluation.csv"), slurp(eval2 / "evaluation.csv"));
  EXPECT_EQ(slurp(eval / "summary.json"), slurp(eval2 / "summary.json"));

  // the same seed and config reproduce the model exactly
  const fs::path again = dir / "again";
  ASSERT_EQ(causact("train reach --config smoke --seed 5 --out " + again.string()).code, 0);
  EXPECT_TRUE(causact::learning::loadModelFile((again / "model.causact").string()) == r);
}

std::string slurpFile(const fs::path& p) {
  std::ifstream f(p);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

TEST(Cli, SmokeCurriculumWritesEveryFileOfTheContract) {
  const fs::path dir = freshDir("curriculum");
  const fs::path out = dir / "run";
  const auto r = causact("curriculum --config smoke --seed 3 --threads 2 --trials 1 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"summary.json", "evaluation.csv", "figure7.png", "run.json", "config.json",
                        "locations.csv", "learning_reach.csv", "learning_simple.csv",
                        "learning_causative.csv", "models/model.causact", "models/config.json",
                        "models/locations.csv", "models/world.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto model = causact::learning::loadModelFile((out / "models/model.causact").string());
  EXPECT_TRUE(model.reach && model.simple && model.causative);
  std::ifstream summaryFile(out / "summary.json");
  const auto summary = nlohmann::json::parse(summaryFile);
  for (const char* stage : {"reach", "simple", "causative"})
    for (const char* set : {"seen", "unseen"}) EXPECT_TRUE(summary[stage].contains(set)) << stage;
  for (const char* o : {"lever", "door", "plates"})
    EXPECT_TRUE(summary["causative"]["per_object"].contains(o)) << o;
  for (const char* p : {"reach_seen_gt_unseen", "simple_seen_gt_unseen", "causative_seen_gt_unseen",
                        "simple_vs_causative"})
    EXPECT_TRUE(summary["p_values"][p].is_number()) << p;
  EXPECT_EQ(summary["seed"], 3);
  std::ifstream runFile(out / "run.json");
  const auto run = nlohmann::json::parse(runFile);
  for (const char* t : {"reach", "simple", "causative", "evaluation"})
    EXPECT_TRUE(run["timings"][t]["wall_s"].is_number()) << t;
  EXPECT_TRUE(r.out.find("causative") != std::string::npos);  // the results table
  EXPECT_TRUE(r.out.find("plain reaches that grasped, slapped or punched") != std::string::npos)
      << r.out;

  // simple and causative trained side by side (run.json names them) give the records and
  // networks that `train` gives for each alone, from the curriculum's reach network
  EXPECT_EQ(run["timings"]["side_by_side"], nlohmann::json({"simple", "causative"}));
  for (const std::string stage : {"simple", "causative"}) {
    const fs::path alone = dir / ("alone_" + stage);
    ASSERT_EQ(causact("train " + stage + " --config smoke --seed 3 --threads 1 --models " +
                      (out / "models").string() + " --out " + alone.string())
                  .code,
              0)
        << stage;
    EXPECT_EQ(slurpFile(alone / ("learning_" + stage + ".csv")),
              slurpFile(out / ("learning_" + stage + ".csv")))
        << stage;
    const auto trained = causact::learning::loadModelFile((alone / "model.causact").string());
    EXPECT_TRUE(trained.reach == model.reach);
    if (stage == "simple") {
      EXPECT_TRUE(trained.simple == model.simple);
    } else {
      EXPECT_TRUE(trained.causative == model.causative);
    }
  }

  // the models directory is self-contained: evaluating it (one thread this time) gives the
  // curriculum's evaluation exactly, though the curriculum evaluated reach and each
  // side-by-side stage as soon as it was trained
  EXPECT_GE(run["timings"]["evaluation"]["wall_s"].get<double>(), 0.0);
  for (const char* stage : {"reach", "simple", "causative"})
    EXPECT_TRUE(run["timings"]["evaluation"]["stages_wall_s"][stage].is_number()) << stage;
  const fs::path eval = dir / "eval";
  ASSERT_EQ(causact("evaluate --seed 3 --trials 1 --models " + (out / "models").string() +
                    " --out " + eval.string())
                .code,
            0);
  EXPECT_EQ(slurpFile(eval / "evaluation.csv"), slurpFile(out / "evaluation.csv"));
  std::ifstream evalSummaryFile(eval / "summary.json");
  auto evalSummary = nlohmann::json::parse(evalSummaryFile);
  auto curriculumSummary = summary;
  for (auto* s : {&evalSummary, &curriculumSummary}) {
    s->erase("models");
    s->erase("paper_figure7");
  }
  EXPECT_EQ(evalSummary, curriculumSummary);
  // evaluate takes the trained objects from the directory's config.json: a corrupt one is
  // refused (exit 2) before anything is written
  const fs::path corrupt = dir / "corrupt";
  fs::copy(out / "models", corrupt);
  std::ofstream(corrupt / "config.json") << "{ not json";
  EXPECT_EQ(causact("evaluate --models " + corrupt.string() + " --out " + (dir / "eval_corrupt").string()).code, 2);
  EXPECT_FALSE(fs::exists(dir / "eval_corrupt"));

  // models trained in another world (another revision in world.json, or none recorded) are
  // refused by evaluate and by training that builds on them, naming the revisions
  std::ifstream worldFile(out / "models/world.json");
  auto world = nlohmann::json::parse(worldFile);
  EXPECT_EQ(world, nlohmann::json::parse(causact("describe --json").out));
  const int revision = world["world_revision"].get<int>();
  const fs::path other = dir / "other_world";
  fs::copy(out / "models", other);
  world["world_revision"] = revision + 1;
  std::ofstream(other / "world.json") << world.dump(2);
  const auto refused = causact("evaluate --models " + other.string() + " --out " + (dir / "eval_other").string(), true);
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.out.find("world revision " + std::to_string(revision + 1)), std::string::npos) << refused.out;
  EXPECT_FALSE(fs::exists(dir / "eval_other"));
  EXPECT_EQ(causact("train causative --config smoke --models " + other.string() + " --out " +
                    (dir / "train_other").string())
                .code,
            2);
  EXPECT_FALSE(fs::exists(dir / "train_other"));
  fs::remove(other / "world.json");
  EXPECT_EQ(causact("evaluate --models " + other.string() + " --out " + (dir / "eval_other").string()).code, 2);
  EXPECT_FALSE(fs::exists(dir / "eval_other"));

  // the same seed and config reproduce the whole run, here on one thread instead of two
  const fs::path again = dir / "again";
  ASSERT_EQ(causact("curriculum --config smoke --seed 3 --threads 1 --trials 1 --out " + again.string()).code, 0);
  for (const char* f : {"summary.json", "evaluation.csv", "learning_reach.csv", "learning_simple.csv",
                        "learning_causative.csv", "models/model.causact", "config.json"})
    EXPECT_EQ(slurpFile(again / f), slurpFile(out / f)) << f;

  // an existing output directory is refused
  EXPECT_EQ(causact("curriculum --config smoke --out " + out.string()).code, 2);
}

TEST(Cli, StudyFailuresRejectsBadInputWithoutWriting) {
  const fs::path dir = freshDir("study_bad");
  const std::string out = (dir / "s").string();
  const fs::path notEval = dir / "not_eval";
  fs::create_directories(notEval / "models");
  std::ofstream(notEval / "evaluation.csv") << "stage,x\n";
  for (const std::string& args : std::vector<std::string>{
           "study", "study failures --out " + out,
           "study failures --from " + (dir / "nowhere").string() + " --out " + out,
           "study failures --models " + (dir / "nowhere").string() + " --out " + out,
           "study failures --from " + notEval.string() + " --out " + out,
           "study failures --models " + (dir / "nowhere").string() + " --threads 0 --out " + out,
           "study learned-vs-optimal --out " + out,
           "study learned-vs-optimal --from " + notEval.string() + " --out " + out,
           "study learned-vs-optimal --models " + (dir / "nowhere").string() + " --out " + out,
           "study learned-vs-optimal --from " + notEval.string() + " --intervals 2 --out " + out})
    EXPECT_EQ(causact(args).code, 2) << args;
  EXPECT_FALSE(fs::exists(out));
}

// The whole study on a smoke reach model at two locations: every file, one row per failure,
// and the re-runs reproduce the evaluation it ran first.
TEST(Cli, StudyFailuresWritesItsFilesOnASmokeModel) {
  const fs::path dir = freshDir("study");
  ASSERT_EQ(causact("train reach --config smoke --out " + (dir / "m").string()).code, 0);
  std::ofstream(dir / "two.csv") << "name,x,y,set\nnear,0.32,0.05,seen\nfar,0.42,-0.1,unseen\n";
  const std::string out = (dir / "s").string();
  ASSERT_EQ(causact("study failures --models " + (dir / "m").string() + " --locations " +
                    (dir / "two.csv").string() + " --trials 2 --threads 2 --out " + out)
                .code,
            0);
  for (const char* f : {"evaluation.csv", "failures.csv", "trials.csv", "summary.json", "attribution.png"})
    EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
  const auto s = nlohmann::json::parse(slurpFile(fs::path(out) / "summary.json"));
  EXPECT_EQ(s["trials"], 4);
  EXPECT_EQ(s["reproduced"], 4);
  const int failures = s["stages"]["reach"]["failures"].get<int>();
  EXPECT_EQ(readCsvRows(fs::path(out) / "failures.csv").size(), 1u + failures);
  EXPECT_EQ(readCsvRows(fs::path(out) / "trials.csv").size(), 1u + 4u);
}

// The dynamics study on a smoke reach model at one location given by name: the evaluation, a
// folder per picked trial with its record and both figures, and a page that links them all.
TEST(Cli, StudyDynamicsShowsEachActionsTrialsOnOnePage) {
  const fs::path dir = freshDir("dynamics");
  const fs::path models = dir / "m";
  ASSERT_EQ(causact("train reach --config smoke --out " + models.string()).code, 0);
  const fs::path out = dir / "d";
  const auto r = causact("study dynamics --models " + models.string() +
                         " --location seen2 --trials 3 --frames 2 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(readCsvRows(out / "evaluation.csv").size(), 1u + 3u);  // header + 3 reach trials
  const auto study = nlohmann::json::parse(slurpFile(out / "study.json"));
  EXPECT_EQ(study["location"]["name"], "seen2");
  ASSERT_EQ(study["actions"].size(), 1u);
  const auto& touch = study["actions"][0];
  EXPECT_EQ(touch["action"], "touch");
  EXPECT_EQ(touch["trials"], 3);
  const int successes = touch["successes"].get<int>();
  // a success is shown if any trial succeeded, a failure if any failed
  EXPECT_EQ(touch["picked"].size(), std::size_t(successes > 0) + std::size_t(successes < 3));
  const std::string page = slurpFile(out / "index.html");
  for (const auto& p : touch["picked"]) {
    const std::string folder = p["dir"].get<std::string>();
    EXPECT_TRUE(p["reproduced"].get<bool>()) << folder;
    EXPECT_TRUE(fs::exists(out / folder / "trial" / "timeseries.csv")) << folder;
    for (const char* figure : {"dynamics.png", "filmstrip.png"}) {
      EXPECT_GT(countColours(out / folder / figure), 200u) << folder << "/" << figure;
      EXPECT_NE(page.find("src=\"" + folder + "/" + figure + "\""), std::string::npos) << folder;
    }
    EXPECT_EQ(p["mechanism"].is_null(), p["success"].get<bool>()) << folder;
  }
  // refused before anything is written: no models, an unknown location, a stage the models
  // lack, an existing output directory
  const fs::path none = dir / "none";
  for (const std::string& args : std::vector<std::string>{
           "study dynamics --models " + (dir / "nowhere").string() + " --out " + none.string(),
           "study dynamics --models " + models.string() + " --location seen9 --out " + none.string(),
           "study dynamics --models " + models.string() + " --stages simple --out " + none.string(),
           "study dynamics --models " + models.string() + " --frames 1 --out " + none.string(),
           "study dynamics --models " + models.string() + " --out " + out.string()})
    EXPECT_EQ(causact(args).code, 2) << args;
  EXPECT_FALSE(fs::exists(none));
}

// The optimal movement matched to a recorded door trial: its files, the solve's record, the
// optimal path ending at the trial's contact posture, and two replays; refusals write nothing.
TEST(Cli, OptimalMatchesARecordedTrialAndReplaysIt) {
  const fs::path dir = freshDir("optimal");
  const fs::path trial = dir / "t";
  ASSERT_EQ(causact("trial --object door --at 0.4,0.05 --goal 0.1,1.2,1.3 --duration 0.8 --out " +
                    trial.string())
                .code,
            0);
  const auto learned = nlohmann::json::parse(slurpFile(trial / "trial.json"));
  const double contact = learned["outcome"]["first_contact_s"].get<double>();
  ASSERT_GT(contact, 0.0) << "the door trial must touch the door";
  const fs::path out = dir / "o";
  const auto r = causact("optimal --from " + trial.string() + " --cost torque-change --intervals 30 --out " +
                         out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto o = nlohmann::json::parse(slurpFile(out / "optimal.json"));
  EXPECT_EQ(o["ipopt"]["status"], "success");
  EXPECT_TRUE(o["problem"]["palm_velocity_matched"].get<bool>());  // the door has an event
  EXPECT_NEAR(o["problem"]["duration_s"].get<double>(), contact, 1e-12);
  EXPECT_GT(o["costs"]["optimal_effort"].get<double>(), 0.0);
  for (const char* mode : {"open-loop", "tracking"}) {
    const std::string folder = o["replays"][mode]["dir"].get<std::string>();
    EXPECT_TRUE(fs::exists(out / folder / "timeseries.csv")) << mode;
    EXPECT_TRUE(o["replays"][mode]["same_outcome_as_learned"].is_boolean()) << mode;
  }
  // the optimal path's last row is the trial's posture at first contact
  const auto rows = readCsvRows(out / "timeseries.csv");
  const auto trialRows = readCsvRows(trial / "timeseries.csv");
  ASSERT_GT(rows.size(), 2u);
  EXPECT_EQ(rows[0][0], "t");
  EXPECT_NEAR(std::stod(rows.back()[0]), contact, 1e-9);
  int contactRows = 0;
  for (const auto& row : trialRows) {
    if (row[0] == "t" || std::abs(std::stod(row[0]) - contact) >= 1e-9) continue;
    ++contactRows;
    for (int j = 1; j <= 3; ++j) {
      EXPECT_NEAR(std::stod(rows.back()[j]), std::stod(row[1 + j]), 1e-6) << j;  // t, phase, q1..
    }
  }
  EXPECT_EQ(contactRows, 1);
  EXPECT_TRUE(o["problem"]["notes"].empty()) << "the contact posture was clamped";
  // refusals: no directory, a malformed one, a trial without contact, a bad cost, an existing
  // output directory
  const fs::path bad = dir / "bad";
  fs::create_directories(bad);
  std::ofstream(bad / "trial.json") << "{\"spec\": 3}";
  std::ofstream(bad / "timeseries.csv") << "t,q1\n0,0\n";
  const fs::path free = dir / "free";
  ASSERT_EQ(causact("trial --object none --goal 0.1,1.2,1.3 --duration 0.3 --out " + free.string()).code, 0);
  const fs::path none = dir / "none";
  for (const std::string& args : std::vector<std::string>{
           "optimal --from " + (dir / "nowhere").string() + " --out " + none.string(),
           "optimal --from " + bad.string() + " --out " + none.string(),
           "optimal --from " + free.string() + " --out " + none.string(),
           "optimal --from " + trial.string() + " --cost jerkiness --out " + none.string(),
           "optimal --from " + trial.string() + " --intervals 2 --out " + none.string(),
           "optimal --from " + trial.string() + " --out " + out.string()})
    EXPECT_EQ(causact(args).code, 2) << args;
  EXPECT_FALSE(fs::exists(none));
}

TEST(Cli, TrainRejectsBadInputWithoutWriting) {
  const fs::path dir = freshDir("train_bad");
  const std::string out = (dir / "m").string();
  for (const std::string& args : std::vector<std::string>{
           "train fly --out " + out, "train reach --config huge --out " + out,
           "train simple --config smoke --out " + out,
           "train reach --config smoke --seed -1 --out " + out,
           "train reach --config smoke --models " + dir.string() + " --out " + out,
           "train reach --config smoke --seed 1180591620717411303424 --out " + out,  // 2^70
           "curriculum --config smoke --seed 18446744073709551616 --out " + out,     // 2^64
           "train simple --config smoke --models " + (dir / "nowhere").string() + " --out " + out,
           "train reach --config smoke --locations " + (dir / "none.csv").string() + " --out " + out,
           "train causative --config smoke --out " + out,
           "curriculum --config smoke --stages reach,fly --out " + out,
           "curriculum --config smoke --stages simple --out " + out,
           "curriculum --config smoke --threads 0 --out " + out})
    EXPECT_EQ(causact(args).code, 2) << args;
  EXPECT_TRUE(fs::is_empty(dir));
}



TEST(Cli, PerturbationMapRunsTheTrialOfEveryCell) {
  const fs::path dir = freshDir("map");
  const std::string base = "map --at 0.44,0 --goal=-0.21,1.215,1.215 --values=-0.5,0.5 --duration 1";
  ASSERT_EQ(causact(base + " --out " + (dir / "one").string()).code, 0);
  ASSERT_EQ(causact(base + " --threads 2 --out " + (dir / "two").string()).code, 0);
  // results do not depend on the thread count
  EXPECT_EQ(slurpFile(dir / "one" / "map.csv"), slurpFile(dir / "two" / "map.csv"));

  const auto rows = readCsvRows(dir / "one" / "map.csv");
  ASSERT_EQ(rows.size(), 9u);  // header + 2³ cells, az slowest
  EXPECT_EQ(rows[0][0], "d_az");
  ASSERT_EQ(rows[0].size(), 16u);
  EXPECT_EQ(rows[0][12], "grasp_hold_s");
  EXPECT_EQ(rows[0][13], "grasp_squeeze_n");
  EXPECT_EQ(rows[0][14], "integrator");
  EXPECT_EQ(rows[0][15], "fallback_reason");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 16u) << "row " << i;
    EXPECT_EQ(rows[i][15], "") << "row " << i;  // healthy cells: no fallback ran
  }
  EXPECT_EQ(std::stod(rows[1][0]), -0.5);
  EXPECT_EQ(std::stod(rows[1][2]), -0.5);
  EXPECT_EQ(std::stod(rows[2][2]), 0.5);
  EXPECT_EQ(std::stod(rows[8][0]), 0.5);
  std::map<std::string, int> labels;
  for (std::size_t i = 1; i < rows.size(); ++i) ++labels[rows[i][3]];

  std::ifstream j(dir / "one" / "map.json");
  const auto record = nlohmann::json::parse(j);
  EXPECT_EQ(record["summary"]["cells"], 8);
  int total = 0;
  for (const auto& [label, v] : record["summary"]["outcomes"].items()) {
    EXPECT_EQ(v["count"].get<int>(), labels[label]) << label;
    total += v["count"].get<int>();
  }
  EXPECT_EQ(total, 8);
  EXPECT_EQ(record["base_trial"]["object"], "cylinder");

  // two cells re-run through `causact trial` give the same class and score
  for (int i : {1, 6}) {
    const auto& f = rows[i];
    const fs::path trial = dir / ("trial" + std::to_string(i));
    ASSERT_EQ(causact("trial --at 0.44,0 --goal=-0.21,1.215,1.215 --duration 1 --perturb=" + f[0] +
                      "," + f[1] + "," + f[2] + " --out " + trial.string())
                  .code,
              0);
    std::ifstream t(trial / "trial.json");
    const auto outcome = nlohmann::json::parse(t)["outcome"];
    EXPECT_EQ(outcome["tactile"]["class"].get<std::string>(), f[4]) << i;
    EXPECT_NEAR(outcome["tactile"]["score"].get<double>(), std::stod(f[5]), 1e-12) << i;
    EXPECT_NEAR(outcome["tactile"]["grasp_hold_s"].get<double>(), std::stod(f[12]), 1e-12) << i;
    EXPECT_NEAR(outcome["tactile"]["grasp_squeeze_n"].get<double>(), std::stod(f[13]), 1e-12) << i;
    EXPECT_EQ(outcome["integrator"].get<std::string>(), f[14]) << i;
  }
  // a cell scores as a grasp exactly when its opposition lasted graspHoldTime
  for (std::size_t i = 1; i < rows.size(); ++i)
    EXPECT_EQ(std::stod(rows[i][12]) >= causact::TactileParameters{}.graspHoldTime,
              std::stod(rows[i][6]) > 0.0) << i;

  // bad input: exit 2, nothing written; an existing map is not overwritten
  const fs::path bad = dir / "bad";
  for (const std::string& args :
       {std::string("map --goal=0,1,1 --values=a,b"), std::string("map --goal=0,1,1 --values="),
        std::string("map --goal=0,1,1 --threads 0"), std::string("map --goal=0,1,1 --at 2,0"),
        std::string("map --goal=9,1,1"), std::string("map --goal=0,1,1 --object banana")}) {
    EXPECT_EQ(causact(args + " --out " + bad.string()).code, 2) << args;
    EXPECT_FALSE(fs::exists(bad) && !fs::is_empty(bad)) << args;
  }
  const std::string before = slurpFile(dir / "one" / "map.csv");
  EXPECT_EQ(causact(base + " --out " + (dir / "one").string()).code, 2);
  EXPECT_EQ(slurpFile(dir / "one" / "map.csv"), before);
}

}  // namespace
