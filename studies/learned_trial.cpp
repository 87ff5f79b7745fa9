#include "studies/learned_trial.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "objects/object_catalog.h"
#include "studies/cli_errors.h"

namespace causact {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

ArmAngles anglesOf(const json& a) { return {a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()}; }
std::array<double, 3> triple(const json& a) { return anglesOf(a); }

}  // namespace

LearnedTrial learnedTrialOf(const TrialSpec& spec, const TrialRecord& record, std::string dir) {
  LearnedTrial r;
  r.dir = std::move(dir);
  r.spec = spec;
  for (const TrialSample& x : record.samples) {
    r.t.push_back(x.t);
    r.q.push_back(x.q);
    r.u.push_back(x.u);
    r.torque.push_back(x.torques.pid);
    r.hand.push_back(x.hand);
  }
  r.firstContact = record.outcome.firstContactTime;
  r.switchTimes = record.outcome.switchTimes;
  r.switchAngles = record.outcome.switchAngles;
  r.tactileClass = toString(record.outcome.tactile.winner);
  if (record.outcome.event.event) r.event = toString(*record.outcome.event.event);
  return r;
}

LearnedTrial readLearnedTrial(const std::string& dir) {
  LearnedTrial r;
  r.dir = dir;
  const fs::path jsonPath = fs::path(dir) / "trial.json", csvPath = fs::path(dir) / "timeseries.csv";
  std::ifstream jf(jsonPath);
  if (!jf) throw BadInput("--from: cannot read '" + jsonPath.string() + "'");
  try {
    const json t = json::parse(jf);
    const json& s = t.at("spec");
    r.spec.object = s.at("object").get<std::string>();
    r.spec.at = {s.at("at_m").at(0).get<double>(), s.at("at_m").at(1).get<double>()};
    r.spec.duration = s.at("duration_s").get<double>();
    r.spec.sampleInterval = s.at("sample_interval_s").get<double>();
    r.spec.integrator.kind = parseIntegratorKind(s.at("integrator").at("kind").get<std::string>());
    r.spec.integrator.accuracy = s.at("integrator").at("accuracy").get<double>();
    const json& pid = s.at("pid");
    r.spec.pid.kp = triple(pid.at("kp"));
    r.spec.pid.ki = triple(pid.at("ki"));
    r.spec.pid.kd = triple(pid.at("kd"));
    r.spec.pid.torqueLimit = triple(pid.at("torque_limit"));
    const json& o = t.at("outcome");
    r.firstContact = o.at("first_contact_s").get<double>();
    for (const json& sw : o.at("switches")) {
      r.switchTimes.push_back(sw.at("t_s").get<double>());
      r.switchAngles.push_back(anglesOf(sw.at("arm_rad")));
    }
    r.tactileClass = o.at("tactile").at("class").get<std::string>();
    if (o.at("event").at("event").is_string()) r.event = o.at("event").at("event").get<std::string>();
  } catch (const BadInput&) {
    throw;
  } catch (const std::exception& e) {
    throw BadInput("--from: " + jsonPath.string() + " is not a trial record: " + e.what());
  }
  std::ifstream cf(csvPath);
  if (!cf) throw BadInput("--from: cannot read '" + csvPath.string() + "'");
  std::string line;
  if (!std::getline(cf, line)) throw BadInput("--from: '" + csvPath.string() + "' is empty");
  std::map<std::string, std::size_t> column;
  {
    std::istringstream ss(line);
    std::size_t i = 0;
    for (std::string name; std::getline(ss, name, ',');) column[name] = i++;
  }
  std::vector<std::size_t> at;
  for (const char* name : {"t", "q1", "q2", "q3", "u1", "u2", "u3", "tau_pid1", "tau_pid2", "tau_pid3",
                           "hand_x", "hand_y", "hand_z"}) {
    const auto it = column.find(name);
    if (it == column.end()) throw BadInput("--from: " + csvPath.string() + ": no column '" + name + "'");
    at.push_back(it->second);
  }
  for (int lineNo = 2; std::getline(cf, line); ++lineNo) {
    std::vector<double> cells;
    std::istringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) {
      try {
        std::size_t used = 0;
        cells.push_back(std::stod(cell, &used));
        if (used != cell.size()) throw std::invalid_argument(cell);
      } catch (const std::exception&) {
        cells.push_back(std::nan(""));
      }
    }
    for (std::size_t a : at)
      if (a >= cells.size() || !std::isfinite(cells[a]))
        throw BadInput("--from: " + csvPath.string() + ":" + std::to_string(lineNo) +
                       ": a missing or malformed number");
    r.t.push_back(cells[at[0]]);
    r.q.push_back({cells[at[1]], cells[at[2]], cells[at[3]]});
    r.u.push_back({cells[at[4]], cells[at[5]], cells[at[6]]});
    r.torque.push_back({cells[at[7]], cells[at[8]], cells[at[9]]});
    r.hand.push_back({cells[at[10]], cells[at[11]], cells[at[12]]});
  }
  if (r.t.size() < 2) throw BadInput("--from: " + csvPath.string() + " holds fewer than two samples");
  return r;
}

TrialMatch matchLearnedTrial(const LearnedTrial& trial, const optimal::RigidArmModel& model,
                             VelocityMatch velocity) {
  if (trial.firstContact <= 0)
    throw BadInput("--from: '" + trial.dir + "' has no contact with its object to match");
  TrialMatch m;
  std::size_t k = 0;
  while (k + 1 < trial.t.size() && trial.t[k] < trial.firstContact - 1e-9) ++k;
  m.contactSample = static_cast<int>(k);
  auto clamp = [&](ArmAngles q, const std::string& what) {
    for (int j = 0; j < 3; ++j) {
      const double c = std::clamp(q[j], model.range[j].low, model.range[j].high);
      if (c != q[j])
        m.notes.push_back(what + ": joint " + std::to_string(j + 1) + " clamped from " +
                          std::to_string(q[j]) + " into its range");
      q[j] = c;
    }
    return q;
  };
  m.target.start = model.rest;
  m.target.duration = trial.t[k];
  m.target.end = clamp(trial.q[k], "contact posture");
  for (std::size_t i = 0; i < trial.switchTimes.size(); ++i) {
    const double ts = trial.switchTimes[i];
    // a switch within one sample of the start or of the contact is no interior point
    if (ts <= trial.spec.sampleInterval || ts >= m.target.duration - trial.spec.sampleInterval) continue;
    if (!m.target.viaTimes.empty() && ts <= m.target.viaTimes.back() + trial.spec.sampleInterval) continue;
    m.target.viaTimes.push_back(ts);
    m.target.viaPostures.push_back(clamp(trial.switchAngles[i], "switch posture"));
  }
  bool match = velocity == VelocityMatch::Yes;
  if (velocity == VelocityMatch::Auto) {
    const bool strike = trial.tactileClass == "slap" || trial.tactileClass == "punch";
    const bool eventful = trial.spec.object != "none" && makeObject(trial.spec.object)->affordedEvent();
    match = strike || eventful;
  }
  if (match) {
    const Eigen::Vector3d q(trial.q[k][0], trial.q[k][1], trial.q[k][2]);
    const Eigen::Vector3d u(trial.u[k][0], trial.u[k][1], trial.u[k][2]);
    m.target.endPalmVelocity = optimal::calcPalmVelocity<double>(model, q, u);
    m.velocityMatched = true;
  }
  return m;
}

bool givesLearnedOutcome(const LearnedTrial& trial, const TrialRecord& replay) {
  const auto& event = replay.outcome.event.event;
  if (trial.event) return event && toString(*event) == *trial.event;
  return toString(replay.outcome.tactile.winner) == trial.tactileClass;
}

std::pair<double, double> calcLearnedCosts(const LearnedTrial& trial, int last) {
  double effort = 0, change = 0;
  for (int k = 0; k < last; ++k) {
    const double h = trial.t[k + 1] - trial.t[k];
    double a = 0, b = 0, d = 0;
    for (int j = 0; j < 3; ++j) {
      a += trial.torque[k][j] * trial.torque[k][j];
      b += trial.torque[k + 1][j] * trial.torque[k + 1][j];
      const double rate = (trial.torque[k + 1][j] - trial.torque[k][j]) / h;
      d += rate * rate;
    }
    effort += 0.5 * h * (a + b);
    change += h * d;
  }
  return {effort, change};
}

}  // namespace causact
