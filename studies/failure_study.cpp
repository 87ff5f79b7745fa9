#include "studies/failure_study.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "learning/motor_programs.h"
#include "learning/trial_record.h"
#include "studies/cli_errors.h"
#include "studies/parallel_rows.h"
#include "studies/simulated_stage_world.h"
#include "studies/statistics.h"
#include "studies/torque_share.h"

namespace causact {

using nlohmann::json;

namespace {

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

constexpr const char* kHeader =
    "stage,request,location,set,x,y,success,outcome,failure,score,goal_az,goal_pitch,goal_elbow,"
    "delta1_az,delta1_pitch,delta1_elbow,delta2_az,delta2_pitch,delta2_elbow,perturbations_ended";

ObjectEvent eventOf(learning::CausativeAction a) {
  switch (a) {
    case learning::CausativeAction::Bend: return ObjectEvent::Bend;
    case learning::CausativeAction::Open: return ObjectEvent::Open;
    case learning::CausativeAction::Squash: return ObjectEvent::Squash;
  }
  return ObjectEvent::Bend;
}

/// The label of a counterfactual's run: "success", or its failure mechanism.
std::string resultLabel(const TrialSpec& spec, const TrialRecord& r, const RequestedOutcome& want) {
  if (isSuccess(r, want)) return "success";
  return toString(labelFailure(spec, r, want, spec.world.arm).mechanism);
}

}  // namespace

std::vector<EvaluationRow> readEvaluationCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw BadInput("--from: cannot read '" + path + "'");
  std::string line;
  // evaluation.csv gained a last column, fallback_reason (quoted where it holds commas);
  // files written before it are read too
  if (!std::getline(in, line) || (line != kHeader && line != std::string(kHeader) + ",fallback_reason"))
    throw BadInput("--from: '" + path + "' is not an evaluation.csv (its header differs)");
  const bool hasFallbackReason = line != kHeader;
  std::vector<EvaluationRow> rows;
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    const std::string where = "--from: " + path + ":" + std::to_string(lineNo);
    const std::vector<std::string> c = splitCells(line);
    if (hasFallbackReason ? c.size() < 21 : c.size() != 20)
      throw BadInput(where + ": expected " + (hasFallbackReason ? "21" : "20") + " cells, got " +
                     std::to_string(c.size()));
    EvaluationRow r;
    const auto stage = learning::parseStage(c[0]);
    if (!stage) throw BadInput(where + ": unknown stage '" + c[0] + "'");
    r.stage = *stage;
    r.request = c[1];
    r.location = c[2];
    r.set = c[3];
    r.outcome = c[7];
    if (c[6] != "0" && c[6] != "1") throw BadInput(where + ": success must be 0 or 1");
    r.success = c[6] == "1";
    const auto xy = parseNumberList(c[4] + "," + c[5], 2, where + ": x,y");
    r.x = xy[0];
    r.y = xy[1];
    const auto g = parseNumberList(c[10] + "," + c[11] + "," + c[12], 3, where + ": goal");
    r.goal = {g[0], g[1], g[2]};
    for (int k = 0; k < 2; ++k) {
      const std::size_t at = 13 + 3 * k;
      if (c[at].empty() && c[at + 1].empty() && c[at + 2].empty()) continue;
      const auto d = parseNumberList(c[at] + "," + c[at + 1] + "," + c[at + 2], 3,
                                     where + ": delta" + std::to_string(k + 1));
      r.perturbations.push_back({d[0], d[1], d[2]});
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

const std::vector<Counterfactual>& counterfactuals() {
  static const std::vector<Counterfactual> all{
      {"gravity", FeedforwardKind::Gravity, 1.0},
      {"velocity", FeedforwardKind::Velocity, 1.0},
      {"gravity+velocity", FeedforwardKind::GravityVelocity, 1.0},
      {"computed-torque", FeedforwardKind::ComputedTorque, 1.0},
      {"gains-x2", FeedforwardKind::None, 2.0}};
  return all;
}

TrialSpec makeRowSpec(const EvaluationRow& row, const learning::LearnerConfig& config,
                      const Counterfactual& c) {
  using learning::Stage;
  TrialSpec spec;  // as SimulatedWorlds builds its worlds: the default spec
  const learning::TrialParams& stage = row.stage == Stage::Reach    ? config.reach.trial
                                       : row.stage == Stage::Simple ? config.simple.trial
                                                                    : config.causative.trial;
  applyStageTrialParams(spec, stage);
  spec.stopAtFullTouch = row.stage == Stage::Reach;  // as the reach evaluation trial
  spec.object = row.stage == Stage::Reach    ? config.reach.object
                : row.stage == Stage::Simple ? config.simple.object
                                             : row.request;
  spec.at = {row.x, row.y};
  spec.schedule.goal = clampToJointRanges(row.goal, spec.world.arm);
  spec.schedule.perturbations = row.perturbations;
  spec.feedforward = c.feedforward;
  spec.pid.scaleFeedback(c.gainScale);
  return spec;
}

RequestedOutcome requestedOutcome(const EvaluationRow& row, const learning::LearnerConfig& config) {
  using learning::Stage;
  if (row.stage == Stage::Reach) return {TactileClass::Touch, std::nullopt};
  if (row.stage == Stage::Simple) {
    for (auto p : {learning::SimpleProgram::Grasp, learning::SimpleProgram::Slap,
                   learning::SimpleProgram::Punch})
      if (row.request == learning::getName(p))
        return {parseTactileClass(row.request), std::nullopt};
    throw BadInput("--from: simple request '" + row.request + "' is no program");
  }
  for (const learning::CausativeObject& o : config.causative.objects)
    if (o.name == row.request) return {std::nullopt, eventOf(o.affords)};
  throw BadInput("--from: causative object '" + row.request + "' is not in the configuration");
}

std::vector<StudiedTrial> runFailureStudy(const std::vector<EvaluationRow>& rows,
                                          const learning::LearnerConfig& config, int threads) {
  if (threads < 1 || threads > 64) throw BadInput("--threads: must lie in [1, 64]");
  std::vector<RequestedOutcome> wants;
  for (const EvaluationRow& r : rows) wants.push_back(requestedOutcome(r, config));  // checks
  std::vector<StudiedTrial> out(rows.size());
  forEachRowInParallel(rows.size(), threads, [&](std::size_t i) {
    StudiedTrial& t = out[i];
    t.row = rows[i];
    const TrialSpec plain = makeRowSpec(rows[i], config);
    const TrialRecord r = runTrial(plain);
    t.success = isSuccess(r, wants[i]);
    t.reproduced = t.success == rows[i].success;
    t.velocityShare = calcVelocityTorqueShare(r);
    t.failure = r.outcome.failure;
    t.fallbackReason = r.outcome.fallbackReason;
    if (!t.success) t.label = labelFailure(plain, r, wants[i], plain.world.arm);
    for (const Counterfactual& c : counterfactuals()) {
      const TrialSpec spec = makeRowSpec(rows[i], config, c);
      const TrialRecord cr = runTrial(spec);
      t.counterfactualSuccess.push_back(isSuccess(cr, wants[i]));
      t.counterfactualLabel.push_back(resultLabel(spec, cr, wants[i]));
    }
  });
  return out;
}

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

void writeRowKey(std::ostream& out, const StudiedTrial& t) {
  out << learning::toString(t.row.stage) << ',' << t.row.request << ',' << t.row.location << ','
      << t.row.set << ',' << number(t.row.x) << ',' << number(t.row.y);
}

}  // namespace

std::string failuresCsv(const std::vector<StudiedTrial>& trials) {
  std::ostringstream csv;
  csv << "stage,request,location,set,x,y,outcome,mechanism,detail,radial_offset_m,"
         "lateral_offset_m,closest_t_s,velocity_share";
  for (const Counterfactual& c : counterfactuals()) csv << ',' << c.name;
  csv << ",fallback_reason\n";
  for (const StudiedTrial& t : trials) {
    if (t.success) continue;
    writeRowKey(csv, t);
    csv << ',' << t.row.outcome << ',' << toString(t.label.mechanism) << ',' << t.label.detail
        << ',' << number(t.label.radialOffset) << ',' << number(t.label.lateralOffset) << ','
        << number(t.label.closestTime) << ',' << number(t.velocityShare);
    for (const std::string& l : t.counterfactualLabel) csv << ',' << l;
    csv << ',' << learning::csvField(t.fallbackReason) << '\n';
  }
  return csv.str();
}

std::string studiedTrialsCsv(const std::vector<StudiedTrial>& trials) {
  std::ostringstream csv;
  csv << "stage,request,location,set,x,y,success,reproduced,velocity_share";
  for (const Counterfactual& c : counterfactuals()) csv << ',' << c.name;
  csv << ",failure,fallback_reason\n";
  for (const StudiedTrial& t : trials) {
    writeRowKey(csv, t);
    csv << ',' << (t.success ? 1 : 0) << ',' << (t.reproduced ? 1 : 0) << ','
        << number(t.velocityShare);
    for (bool s : t.counterfactualSuccess) csv << ',' << (s ? 1 : 0);
    csv << ',' << learning::csvField(t.failure) << ',' << learning::csvField(t.fallbackReason) << '\n';
  }
  return csv.str();
}

namespace {

/// Counts of one group of trials: failures each counterfactual rescues, successes it breaks.
struct Attribution {
  int trials = 0, failures = 0;
  std::vector<int> rescued, broken;
  Attribution() : rescued(counterfactuals().size()), broken(counterfactuals().size()) {}
  void add(const StudiedTrial& t) {
    ++trials;
    failures += t.success ? 0 : 1;
    for (std::size_t k = 0; k < counterfactuals().size(); ++k) {
      if (!t.success && t.counterfactualSuccess[k]) ++rescued[k];
      if (t.success && !t.counterfactualSuccess[k]) ++broken[k];
    }
  }
  json toJson() const {
    json j = {{"trials", trials}, {"failures", failures}};
    const int successes = trials - failures;
    for (std::size_t k = 0; k < counterfactuals().size(); ++k)
      j["counterfactuals"][counterfactuals()[k].name] = {
          {"rescued", rescued[k]},
          {"rescued_share", failures ? json(double(rescued[k]) / failures) : json(nullptr)},
          {"broken", broken[k]},
          {"broken_share", successes ? json(double(broken[k]) / successes) : json(nullptr)}};
    return j;
  }
};

json velocityShareJson(const std::vector<StudiedTrial>& trials) {
  std::vector<double> failed, succeeded;
  for (const StudiedTrial& t : trials) (t.success ? succeeded : failed).push_back(t.velocityShare);
  auto mean = [](const std::vector<double>& v) {
    if (v.empty()) return json(nullptr);
    double s = 0;
    for (double x : v) s += x;
    return json(s / v.size());
  };
  json j = {{"failed_mean", mean(failed)},
            {"successful_mean", mean(succeeded)},
            {"failed", failed.size()},
            {"successful", succeeded.size()},
            {"p_failed_gt_successful", nullptr}};
  if (!failed.empty() && !succeeded.empty())
    j["p_failed_gt_successful"] = calcUnpairedTTest(failed, succeeded).pOneSided;
  return j;
}

}  // namespace

json summarizeFailureStudy(const std::vector<StudiedTrial>& trials) {
  json summary = json::object();
  std::map<std::string, Attribution> byStage, byRequest, byStageSet;
  std::map<std::string, std::map<std::string, int>> mechanisms;
  std::map<std::string, std::vector<StudiedTrial>> stageTrials;
  Attribution all;
  int reproduced = 0;
  for (const StudiedTrial& t : trials) {
    const std::string stage = learning::toString(t.row.stage);
    all.add(t);
    byStage[stage].add(t);
    byStageSet[stage + "/" + t.row.set].add(t);
    byRequest[stage + "/" + t.row.request + "/" + t.row.set].add(t);
    if (!t.success) ++mechanisms[stage][toString(t.label.mechanism)];
    stageTrials[stage].push_back(t);
    reproduced += t.reproduced ? 1 : 0;
  }
  summary["trials"] = trials.size();
  summary["reproduced"] = reproduced;
  summary["all"] = all.toJson();
  summary["all"]["velocity_share"] = velocityShareJson(trials);
  for (auto& [stage, a] : byStage) {
    summary["stages"][stage] = a.toJson();
    summary["stages"][stage]["mechanisms"] = mechanisms[stage];
    summary["stages"][stage]["velocity_share"] = velocityShareJson(stageTrials[stage]);
  }
  for (auto& [key, a] : byStageSet) summary["by_set"][key] = a.toJson();
  for (auto& [key, a] : byRequest) summary["by_request"][key] = a.toJson();
  json names = json::array();
  for (const Counterfactual& c : counterfactuals()) names.push_back(c.name);
  summary["counterfactual_order"] = names;
  return summary;
}

}  // namespace causact
