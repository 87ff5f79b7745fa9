#include "studies/dynamics_study.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "causact/version.h"
#include "learning/motor_programs.h"
#include "studies/cli_errors.h"
#include "studies/filmstrip_command.h"
#include "studies/locations.h"
#include "studies/model_evaluation.h"
#include "studies/output_files.h"
#include "studies/staged_directory.h"
#include "studies/plot_command.h"
#include "studies/torque_share.h"
#include "studies/train_command.h"
#include "studies/trial_files.h"

namespace causact {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::vector<std::size_t>> groupByAction(const std::vector<EvaluationRow>& rows) {
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    auto same = [&](const std::vector<std::size_t>& g) {
      return rows[g[0]].stage == rows[i].stage && rows[g[0]].request == rows[i].request;
    };
    auto g = std::find_if(groups.begin(), groups.end(), same);
    if (g == groups.end())
      groups.push_back({i});
    else
      g->push_back(i);
  }
  return groups;
}

std::vector<PickedTrial> pickRepresentativeTrials(const std::vector<EvaluationRow>& rows) {
  std::vector<PickedTrial> picked;
  for (const std::vector<std::size_t>& group : groupByAction(rows))
    for (bool success : {true, false})
      for (std::size_t k = 0; k < group.size(); ++k)
        if (rows[group[k]].success == success) {
          picked.push_back({group[k], int(k), success});
          break;
        }
  return picked;
}

std::string actionName(const EvaluationRow& row, const learning::LearnerConfig& config) {
  switch (row.stage) {
    case learning::Stage::Reach: return "touch";
    case learning::Stage::Simple: return row.request;
    case learning::Stage::Causative:
      for (const learning::CausativeObject& o : config.causative.objects)
        if (o.name == row.request)
          return std::string(learning::getName(o.affords)) + " (" + o.name + ")";
      return row.request;
  }
  return row.request;
}

std::string actionSlug(const std::string& action) {
  std::string s;
  for (char c : action) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      s += c;
    else if (!s.empty() && s.back() != '-')
      s += '-';
  }
  while (!s.empty() && s.back() == '-') s.pop_back();
  return s;
}

namespace {

std::string escapeHtml(const std::string& text) {
  std::string e;
  for (char c : text) {
    switch (c) {
      case '&': e += "&amp;"; break;
      case '<': e += "&lt;"; break;
      case '>': e += "&gt;"; break;
      case '"': e += "&quot;"; break;
      default: e += c;
    }
  }
  return e;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

/// The location named `name` ("" : the first of set "seen").
NamedLocation findLocation(const std::vector<NamedLocation>& all, const std::string& name,
                           const std::string& file) {
  std::string names;
  for (const NamedLocation& l : all) {
    if (name.empty() ? l.set == "seen" : l.at.name == name) return l;
    names += (names.empty() ? "" : ", ") + l.at.name;
  }
  if (name.empty()) throw BadInput("--location: " + file + " has no location in set 'seen'");
  throw BadInput("--location: '" + name + "' is not in " + file + " (" + names + ")");
}

/// One caption line of a picked trial's re-run.
std::string describeRun(const TrialRecord& r) {
  std::ostringstream s;
  s << "tactile " << toString(r.outcome.tactile.winner) << " (score "
    << fixed(r.outcome.tactile.score, 2) << "), event "
    << (r.outcome.event.event ? toString(*r.outcome.event.event) : std::string("none"));
  if (r.outcome.firstContactTime >= 0)
    s << ", first contact at " << fixed(r.outcome.firstContactTime, 3) << " s";
  else
    s << ", no contact";
  s << ", " << fixed(r.outcome.endTime, 2) << " s simulated";
  if (!r.outcome.failure.empty()) s << ", integrator failure: " << r.outcome.failure;
  return s.str();
}

std::string indexHtml(const json& study) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>causact dynamics study: " << escapeHtml(study["location"]["name"]) << "</title>\n"
    << "<style>body{font-family:sans-serif;max-width:1400px;margin:auto;padding:1em}"
    << "figure{margin:0 0 1.5em 0}img{max-width:100%;border:1px solid #ccc}"
    << "section{border-top:2px solid #444;margin-top:2em}.failure h3{color:#a00}"
    << ".success h3{color:#060}table{border-collapse:collapse}td,th{padding:2px 8px;"
    << "border-bottom:1px solid #ddd;text-align:left}</style>\n</head>\n<body>\n";
  const json& loc = study["location"];
  h << "<h1>Dynamics of the learned actions at " << escapeHtml(loc["name"]) << " ("
    << escapeHtml(loc["set"]) << ", x = " << fixed(loc["x_m"], 3) << " m, y = "
    << fixed(loc["y_m"], 3) << " m)</h1>\n<p>Models: <code>" << escapeHtml(study["models"])
    << "</code>; causact " << escapeHtml(study["version"]) << "; " << study["trials"].get<int>()
    << " evaluation trials per action (the first at the exact placement, the others moved by up "
       "to 1 cm, seed "
    << study["seed"].get<std::uint64_t>()
    << "). For each action: its first successful trial and its first failed one, re-run and "
       "recorded. Each dynamics figure shows joint angles against the goal and the set-point "
       "(perturbation phases shaded), the torque terms, the hand's path and speed, the skin "
       "forces and the object's coordinate; each filmstrip shows the trial at evenly spaced "
       "instants.</p>\n<table><tr><th>action</th><th>successes</th></tr>\n";
  for (const json& a : study["actions"])
    h << "<tr><td>" << escapeHtml(a["action"]) << "</td><td>" << a["successes"].get<int>()
      << " of " << a["trials"].get<int>() << "</td></tr>\n";
  h << "</table>\n";
  for (const json& a : study["actions"]) {
    h << "<section>\n<h2>" << escapeHtml(a["action"]) << " — " << escapeHtml(a["stage"])
      << " stage, " << a["successes"].get<int>() << " of " << a["trials"].get<int>()
      << " succeeded</h2>\n";
    if (a["picked"].empty()) h << "<p>No trial.</p>\n";
    for (const json& p : a["picked"]) {
      const bool ok = p["success"].get<bool>();
      h << "<div class=\"" << (ok ? "success" : "failure") << "\">\n<h3>"
        << (ok ? "Successful" : "Failed") << " trial " << p["index"].get<int>() << " at ("
        << fixed(p["x_m"], 4) << ", " << fixed(p["y_m"], 4) << ") m";
      if (!ok) h << ": " << escapeHtml(p["mechanism"]);
      h << "</h3>\n<p>" << escapeHtml(p["outcome"]) << ". Velocity-dependent torque / PID torque "
        << fixed(p["velocity_share"], 3) << ". <a href=\"" << escapeHtml(p["dir"])
        << "/trial/trial.json\">trial.json</a>, <a href=\"" << escapeHtml(p["dir"])
        << "/trial/timeseries.csv\">timeseries.csv</a>";
      if (!p["reproduced"].get<bool>())
        h << ". <b>The re-run's outcome differs from the evaluation's.</b>";
      h << "</p>\n";
      for (const char* figure : {"dynamics", "filmstrip"})
        h << "<figure><img src=\"" << escapeHtml(p["dir"]) << "/" << figure << ".png\" alt=\""
          << figure << " of " << escapeHtml(a["action"]) << "\"><figcaption>"
          << (std::string(figure) == "dynamics" ? "Dynamics" : "Filmstrip (" + p["view"].get<std::string>() + " view)")
          << " of the " << (ok ? "successful" : "failed") << " " << escapeHtml(a["action"])
          << " trial.</figcaption></figure>\n";
      h << "</div>\n";
    }
    h << "</section>\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

}  // namespace

json runDynamicsStudy(const std::string& models, const std::string& out,
                      const DynamicsStudyOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.trials < 1 || o.trials > 1000) throw BadInput("--trials: must lie in [1, 1000]");
  if (o.threads < 1 || o.threads > 64) throw BadInput("--threads: must lie in [1, 64]");
  if (o.frames < 2 || o.frames > 24) throw BadInput("--frames: must lie in [2, 24]");
  if (o.view != "side" && o.view != "top" && o.view != "eye")
    throw BadInput("--view: must be side, top or eye");
  const learning::ModelFile model = loadModelDirectory(models);  // requireSameWorld first
  const learning::LearnerConfig config = loadModelConfig(models);
  const std::string locFile = evaluationLocationsFile("", models);
  const NamedLocation where = findLocation(readEvaluationLocations("", models), o.location,
                                           locFile.empty() ? "the built-in locations" : locFile);
  StagedDirectory staged(out);  // checked and made before the trials run

  EvaluationOptions eval;
  eval.trials = o.trials;
  eval.seed = o.seed;
  eval.threads = o.threads;
  eval.stages = o.stages;
  eval.setFromConfig(config);
  const Evaluation evaluation = evaluateModel(model, {where}, eval);
  const fs::path evalCsv = staged.path() / "evaluation.csv";
  writeFileAtomically(evalCsv.string(), evaluation.csv);
  const std::vector<EvaluationRow> rows = readEvaluationCsv(evalCsv.string());

  json actions = json::array();
  for (const std::vector<std::size_t>& group : groupByAction(rows)) {
    const EvaluationRow& first = rows[group[0]];
    int successes = 0;
    for (std::size_t i : group) successes += rows[i].success ? 1 : 0;
    actions.push_back({{"action", actionName(first, config)},
                       {"stage", learning::toString(first.stage)},
                       {"request", first.request},
                       {"trials", int(group.size())},
                       {"successes", successes},
                       {"picked", json::array()}});
  }
  for (const PickedTrial& p : pickRepresentativeTrials(rows)) {
    const EvaluationRow& row = rows[p.row];
    const std::string action = actionName(row, config);
    json* entry = nullptr;
    for (json& a : actions)
      if (a["action"] == action) entry = &a;
    const std::string dir = actionSlug(action) + (p.success ? "-success" : "-failure");
    const fs::path folder = staged.path() / dir;
    const TrialSpec spec = makeRowSpec(row, config);
    const TrialRecord record = runTrial(spec);
    const RequestedOutcome want = requestedOutcome(row, config);
    const bool success = isSuccess(record, want);
    writeTrialDirectory((folder / "trial").string(), spec, record);
    plotTrial((folder / "trial").string(), (folder / "dynamics.png").string());
    FilmstripRequest film;
    film.trial = (folder / "trial").string();
    film.frames = o.frames;
    film.view = o.view;
    film.out = (folder / "filmstrip.png").string();
    runFilmstrip(film);
    json picked = {{"dir", dir},
                   {"index", p.index},
                   {"x_m", row.x},
                   {"y_m", row.y},
                   {"success", success},
                   {"reproduced", success == row.success},
                   {"outcome", describeRun(record)},
                   {"velocity_share", calcVelocityTorqueShare(record)},
                   {"mechanism", nullptr},
                   {"view", o.view}};
    if (!success) {
      const FailureLabel label = labelFailure(spec, record, want, spec.world.arm);
      picked["mechanism"] = std::string(toString(label.mechanism)) +
                            (label.detail.empty() ? "" : " (" + label.detail + ")");
    }
    (*entry)["picked"].push_back(picked);
  }
  json study = {{"version", kVersion},
                {"models", models},
                {"location",
                 {{"name", where.at.name}, {"set", where.set}, {"x_m", where.at.x}, {"y_m", where.at.y}}},
                {"trials", o.trials},
                {"seed", o.seed},
                {"threads", o.threads},
                {"frames", o.frames},
                {"view", o.view},
                {"actions", actions}};
  writeFileAtomically((staged.path() / "index.html").string(), indexHtml(study));
  study["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeFileAtomically((staged.path() / "study.json").string(), study.dump(2) + "\n");
  staged.commit();
  return study;
}

}  // namespace causact
