#include "studies/learned_vs_optimal.h"

#include <algorithm>
#include <map>
#include <memory>
#include <sstream>

#include "control/optimal/optimal_replay.h"
#include "studies/cli_errors.h"
#include "studies/dynamics_study.h"
#include "studies/learned_trial.h"
#include "studies/parallel_rows.h"
#include "studies/statistics.h"

namespace causact {

using nlohmann::json;

namespace {


LearnedVsOptimalRow studyRow(const EvaluationRow& evalRow, const learning::LearnerConfig& config,
                             const optimal::RigidArmModel& model, int intervals) {
  LearnedVsOptimalRow out;
  out.row = evalRow;
  out.action = actionName(evalRow, config);
  const TrialSpec spec = makeRowSpec(evalRow, config);
  const TrialRecord record = runTrial(spec);
  out.learnedSuccess = isSuccess(record, requestedOutcome(evalRow, config));
  const LearnedTrial learned = learnedTrialOf(spec, record, evalRow.location);
  out.learnedTactile = learned.tactileClass;
  out.learnedEvent = learned.event.value_or("");
  if (learned.firstContact <= 0) return out;
  const TrialMatch match = matchLearnedTrial(learned, model);
  out.matched = true;
  out.contactTime = match.target.duration;
  out.velocityMatched = match.velocityMatched;
  out.viaPoints = static_cast<int>(match.target.viaTimes.size());
  for (int k = 0; k <= match.contactSample; ++k) {
    out.t.push_back(learned.t[k]);
    out.learnedAngles.push_back(learned.q[k]);
    out.learnedPalm.push_back(learned.hand[k]);
  }
  std::tie(out.learnedEffort, out.learnedTorqueChange) = calcLearnedCosts(learned, match.contactSample);
  if (out.t.size() >= 7) out.learned = calcMovementMetrics(out.t, out.learnedPalm);
  for (optimal::OptimalCost cost : {optimal::OptimalCost::Effort, optimal::OptimalCost::TorqueChange}) {
    auto movement = std::make_shared<optimal::OptimalMovement>(model, cost, match.target,
                                                               spec.pid.torqueLimit, intervals);
    OptimalCounterpart c;
    c.cost = cost;
    c.solve = movement->solve();
    c.solve.z.resize(0);
    c.effort = movement->effortCost();
    c.torqueChange = movement->torqueChangeCost();
    for (double t : out.t) {
      const Eigen::Vector3d q = movement->angles(t);
      const Eigen::Vector3d p = optimal::calcPalmCentre<double>(model, q);
      c.angles.push_back({q[0], q[1], q[2]});
      c.palm.push_back({p[0], p[1], p[2]});
    }
    if (out.t.size() >= 7) c.metrics = calcMovementMetrics(out.t, c.palm);
    for (int m = 0; m < 2; ++m) {
      const auto mode = m == 0 ? optimal::ReplayMode::OpenLoop : optimal::ReplayMode::Tracking;
      const TrialRecord replay = runTrial(optimal::makeReplaySpec(spec, movement, mode));
      c.replayTactile[m] = toString(replay.outcome.tactile.winner);
      c.replayEvent[m] = replay.outcome.event.event ? toString(*replay.outcome.event.event) : "";
      c.replaySame[m] = givesLearnedOutcome(learned, replay);
    }
    out.optimal.push_back(std::move(c));
  }
  return out;
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

/// The action's label without commas, for CSV cells.
std::string cell(std::string s) {
  for (char& c : s)
    if (c == ',') c = ';';
  return s;
}

}  // namespace

std::vector<LearnedVsOptimalRow> runLearnedVsOptimal(const std::vector<EvaluationRow>& rows,
                                                     const learning::LearnerConfig& config,
                                                     const LearnedVsOptimalOptions& options) {
  if (options.threads < 1 || options.threads > 64) throw BadInput("--threads: must lie in [1, 64]");
  if (options.intervals < 4 || options.intervals > 2000)
    throw BadInput("--intervals: must lie in [4, 2000]");
  for (const EvaluationRow& r : rows) requestedOutcome(r, config);  // checks every request
  const TrialSpec defaults;
  const optimal::RigidArmModel model = optimal::RigidArmModel::fromBody(
      ArmHand(defaults.world.arm, defaults.world.hand), defaults.world.gravityAcceleration);
  std::vector<LearnedVsOptimalRow> out(rows.size());
  forEachRowInParallel(rows.size(), options.threads,
                       [&](std::size_t i) { out[i] = studyRow(rows[i], config, model, options.intervals); });
  return out;
}

std::string comparisonCsv(const std::vector<LearnedVsOptimalRow>& rows) {
  std::ostringstream csv;
  csv << "stage,action,location,set,x,y,learned_success,learned_tactile,learned_event,matched,"
         "contact_t_s,velocity_matched,via_points,cost,ipopt_status,converged,iterations,"
         "constraint_violation,effort_ratio,torque_change_ratio,learned_effort,optimal_effort,"
         "learned_torque_change,optimal_torque_change,learned_path_ratio,optimal_path_ratio,"
         "learned_max_deviation_m,optimal_max_deviation_m,learned_peak_speed_m_s,"
         "optimal_peak_speed_m_s,learned_speed_peaks,optimal_speed_peaks,learned_ldlj,optimal_ldlj,"
         "open_loop_tactile,open_loop_event,open_loop_same,tracking_tactile,tracking_event,"
         "tracking_same\n";
  for (const LearnedVsOptimalRow& r : rows) {
    auto key = [&](std::ostream& o) {
      o << learning::toString(r.row.stage) << ',' << cell(r.action) << ',' << r.row.location << ','
        << r.row.set << ',' << number(r.row.x) << ',' << number(r.row.y) << ','
        << (r.learnedSuccess ? 1 : 0) << ',' << r.learnedTactile << ',' << r.learnedEvent << ','
        << (r.matched ? 1 : 0) << ',' << number(r.contactTime) << ',' << (r.velocityMatched ? 1 : 0)
        << ',' << r.viaPoints;
    };
    if (!r.matched) {
      key(csv);
      csv << std::string(27, ',') << '\n';
      continue;
    }
    for (const OptimalCounterpart& c : r.optimal) {
      key(csv);
      const MovementMetrics& l = r.learned;
      const MovementMetrics& o = c.metrics;
      csv << ',' << optimal::toString(c.cost) << ',' << c.solve.status << ','
          << (c.solve.converged ? 1 : 0) << ',' << c.solve.iterations << ','
          << number(c.solve.constraintViolation) << ','
          << number(c.effort > 0 ? r.learnedEffort / c.effort : 0) << ','
          << number(c.torqueChange > 0 ? r.learnedTorqueChange / c.torqueChange : 0) << ','
          << number(r.learnedEffort) << ',' << number(c.effort) << ',' << number(r.learnedTorqueChange)
          << ',' << number(c.torqueChange) << ',' << number(l.pathRatio) << ',' << number(o.pathRatio)
          << ',' << number(l.maxDeviation) << ',' << number(o.maxDeviation) << ','
          << number(l.peakSpeed) << ',' << number(o.peakSpeed) << ',' << l.speedPeaks << ','
          << o.speedPeaks << ',' << number(l.logDimensionlessJerk) << ','
          << number(o.logDimensionlessJerk);
      for (int m = 0; m < 2; ++m)
        csv << ',' << c.replayTactile[m] << ',' << c.replayEvent[m] << ',' << (c.replaySame[m] ? 1 : 0);
      csv << '\n';
    }
  }
  return csv.str();
}

std::string trajectoryCsv(const LearnedVsOptimalRow& r) {
  std::ostringstream csv;
  csv << "t";
  std::vector<std::string> who{"learned"};
  for (const OptimalCounterpart& c : r.optimal)
    who.push_back(c.cost == optimal::OptimalCost::Effort ? "effort" : "torque_change");
  for (const std::string& w : who)
    csv << ',' << w << "_q1," << w << "_q2," << w << "_q3," << w << "_x," << w << "_y," << w << "_z," << w
        << "_speed";
  csv << '\n';
  std::vector<std::vector<double>> speeds{calcSpeeds(r.t, r.learnedPalm)};
  for (const OptimalCounterpart& c : r.optimal) speeds.push_back(calcSpeeds(r.t, c.palm));
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    csv << number(r.t[k]);
    for (std::size_t w = 0; w < who.size(); ++w) {
      const auto& q = w == 0 ? r.learnedAngles[k] : r.optimal[w - 1].angles[k];
      const auto& p = w == 0 ? r.learnedPalm[k] : r.optimal[w - 1].palm[k];
      csv << ',' << number(q[0]) << ',' << number(q[1]) << ',' << number(q[2]) << ',' << number(p[0])
          << ',' << number(p[1]) << ',' << number(p[2]) << ',' << number(speeds[w][k]);
    }
    csv << '\n';
  }
  return csv.str();
}

namespace {

json quartilesJson(const std::vector<double>& v) {
  if (v.empty()) return nullptr;
  const Quartiles q = calcQuartiles(v);
  return {{"q1", q.q1}, {"median", q.median}, {"q3", q.q3}, {"n", q.n}};
}

/// The statistics of one group of (trial, cost) pairs.
struct Group {
  int trials = 0, matched = 0;
  std::map<std::string, std::vector<double>> values;   ///< metric name → values
  std::map<std::string, int> replaySame, replays;      ///< per mode
  void addTrial(const LearnedVsOptimalRow& r) {
    ++trials;
    matched += r.matched ? 1 : 0;
  }
  void addPair(const LearnedVsOptimalRow& r, const OptimalCounterpart& c) {
    if (!c.solve.converged) return;  // counted under non_converged instead
    if (c.effort > 0) values["effort_ratio"].push_back(r.learnedEffort / c.effort);
    if (c.torqueChange > 0) values["torque_change_ratio"].push_back(r.learnedTorqueChange / c.torqueChange);
    values["contact_t_s"].push_back(r.contactTime);
    for (int m = 0; m < 2; ++m) {
      const std::string mode = m == 0 ? "open-loop" : "tracking";
      ++replays[mode];
      replaySame[mode] += c.replaySame[m] ? 1 : 0;
    }
    if (r.t.size() < 7) return;  // contact within 30 ms: too short a path for its metrics
    values["learned_path_ratio"].push_back(r.learned.pathRatio);
    values["optimal_path_ratio"].push_back(c.metrics.pathRatio);
    values["learned_max_deviation_m"].push_back(r.learned.maxDeviation);
    values["optimal_max_deviation_m"].push_back(c.metrics.maxDeviation);
    values["learned_peak_speed_m_s"].push_back(r.learned.peakSpeed);
    values["optimal_peak_speed_m_s"].push_back(c.metrics.peakSpeed);
    values["learned_speed_peaks"].push_back(r.learned.speedPeaks);
    values["optimal_speed_peaks"].push_back(c.metrics.speedPeaks);
    values["learned_ldlj"].push_back(r.learned.logDimensionlessJerk);
    values["optimal_ldlj"].push_back(c.metrics.logDimensionlessJerk);
  }
  json toJson() const {
    json j = {{"trials", trials}, {"matched", matched}};
    for (const auto& [name, v] : values) j[name] = quartilesJson(v);
    for (const auto& [mode, n] : replays)
      j["replay_same_outcome_share"][mode] = n ? double(replaySame.at(mode)) / n : 0.0;
    return j;
  }
};

}  // namespace

json summarizeLearnedVsOptimal(const std::vector<LearnedVsOptimalRow>& rows) {
  // groups: cost → action/set → Group; cost → "all"
  std::map<std::string, std::map<std::string, Group>> groups;
  json nonConverged = json::array();
  int solves = 0, converged = 0;
  for (const char* cost : {"effort", "torque-change"})
    for (const LearnedVsOptimalRow& r : rows) {
      groups[cost][r.action + "/" + r.row.set].addTrial(r);
      groups[cost]["all"].addTrial(r);
      for (const OptimalCounterpart& c : r.optimal) {
        if (optimal::toString(c.cost) != std::string(cost)) continue;
        ++solves;
        if (c.solve.converged) {
          ++converged;
        } else {
          nonConverged.push_back({{"action", r.action}, {"location", r.row.location}, {"x", r.row.x},
                                  {"y", r.row.y}, {"cost", cost}, {"status", c.solve.status},
                                  {"iterations", c.solve.iterations}});
        }
        groups[cost][r.action + "/" + r.row.set].addPair(r, c);
        groups[cost]["all"].addPair(r, c);
      }
    }
  json j;
  for (const auto& [cost, byKey] : groups)
    for (const auto& [key, g] : byKey) j["by_cost"][cost][key] = g.toJson();
  int matched = 0;
  for (const LearnedVsOptimalRow& r : rows) matched += r.matched ? 1 : 0;
  j["trials"] = rows.size();
  j["matched"] = matched;
  j["unmatched"] = static_cast<int>(rows.size()) - matched;
  j["solves"] = solves;
  j["converged"] = converged;
  j["non_converged"] = nonConverged;
  return j;
}

json solveTimesJson(const std::vector<LearnedVsOptimalRow>& rows) {
  json j;
  for (const char* cost : {"effort", "torque-change"}) {
    std::vector<double> t;
    for (const LearnedVsOptimalRow& r : rows)
      for (const OptimalCounterpart& c : r.optimal)
        if (optimal::toString(c.cost) == std::string(cost)) t.push_back(c.solve.wallSeconds);
    j[cost] = quartilesJson(t);
    j[cost + std::string("_max")] = t.empty() ? json(nullptr) : json(*std::max_element(t.begin(), t.end()));
    j[cost + std::string("_all")] = t;
  }
  return j;
}

}  // namespace causact
