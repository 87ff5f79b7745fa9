#include "studies/trial_files.h"

#include <filesystem>
#include <iomanip>
#include <sstream>

#include "biomech/retina/camera.h"
#include "causact/version.h"
#include "studies/model_description.h"
#include "studies/output_files.h"
#include "studies/cli_errors.h"

namespace causact {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json angles(const ArmAngles& a) { return json::array({a[0], a[1], a[2]}); }

}  // namespace

json trialSpecJson(const TrialSpec& s) {
  json perturb = json::array();
  for (const ArmAngles& d : s.schedule.perturbations) perturb.push_back(angles(d));
  const PidGains& g = s.pid;
  return {
      {"object", s.object},
      {"at_m", {s.at.x, s.at.y}},
      {"goal_rad", angles(s.schedule.goal)},
      {"perturbations_rad", perturb},
      {"removal_distance_m", s.schedule.removalDistance},
      {"reach_tolerance_rad", s.schedule.reachTolerance},
      {"settle_speed_rad_s", s.schedule.settleSpeed},
      {"settle_time_s", s.schedule.settleTime},
      {"settle_ends_last", s.schedule.settleEndsLast},
      {"duration_s", s.duration},
      {"sample_interval_s", s.sampleInterval},
      {"integrator",
       {{"kind", toString(s.integrator.kind)},
        {"accuracy", s.integrator.accuracy},
        {"absolute_scale", s.integrator.absoluteScale},
        {"max_step_s", s.integrator.maxStep},
        {"max_steps", s.integrator.maxSteps},
        {"max_rhs_evaluations", s.integrator.maxRhsEvaluations},
        {"fallback", s.integrator.fallback ? json(toString(*s.integrator.fallback)) : json(nullptr)}}},
      {"pid",
       {{"kp", g.kp}, {"ki", g.ki}, {"kd", g.kd}, {"torque_limit", g.torqueLimit},
        {"integral_band_rad", g.integralBand},
        {"set_point_omega_rad_per_s", g.setPointOmega},
        {"feedforward", toString(s.feedforward)},
        {"command", s.command ? nlohmann::json(s.command->describe()) : nlohmann::json(nullptr)}}},
  };
}

json integratorCountersJson(const IntegratorCounters& c) {
  // −1 (not reported by this integrator) is written as null
  const auto count = [](std::int64_t n) { return n < 0 ? json(nullptr) : json(n); };
  return {{"steps", c.steps},
          {"rhs_evaluations", c.rhsEvaluations},
          {"jacobian_rhs_evaluations", count(c.jacobianRhsEvaluations)},
          {"jacobian_evaluations", count(c.jacobianEvaluations)},
          {"newton_setups", count(c.newtonSetups)},
          {"newton_iterations", count(c.newtonIterations)},
          {"newton_failures", count(c.newtonFailures)},
          {"error_test_failures", c.errorTestFailures},
          {"restarts", c.restarts}};
}

json trialOutcomeJson(const TrialOutcome& o) {
  json switches = json::array();
  for (std::size_t i = 0; i < o.switchTimes.size(); ++i)
    switches.push_back({{"t_s", o.switchTimes[i]},
                        {"cause", o.switchCauses[i]},
                        {"hand_to_target_m", o.switchDistances[i]},
                        {"arm_rad", angles(o.switchAngles[i])}});
  const TactileOutcome& t = o.tactile;
  return {
      {"tactile",
       {{"class", toString(t.winner)},
        {"score", t.score},
        {"touch_score", t.touchScore},
        {"rich_scores", {{"grasp", t.richScores[0]}, {"slap", t.richScores[1]}, {"punch", t.richScores[2]}}},
        {"grasp_hold_s", t.graspHold},
        {"grasp_squeeze_n", t.graspSqueeze}}},
      {"event",
       {{"event", o.event.event ? json(toString(*o.event.event)) : json(nullptr)},
        {"score", o.event.score},
        {"peak", o.event.peak},
        {"t_s", o.event.timeOfEvent}}},
      {"first_contact_s", o.firstContactTime},
      {"switches", switches},
      {"failure", o.failure.empty() ? json(nullptr) : json(o.failure)},
      {"failure_message", o.failureMessage},
      {"integrator", toString(o.integrator)},
      {"fallback_reason", o.fallbackReason.empty() ? json(nullptr) : json(o.fallbackReason)},
      {"end_time_s", o.endTime},
      {"integrator_counters", integratorCountersJson(o.counters)},
  };
}

std::vector<std::string> handAngleColumns(const HandParameters& hand) {
  std::vector<std::string> names{"wrist_flexion", "wrist_deviation"};
  for (const DigitParameters& d : hand.digits) {
    names.push_back(d.name + "_base");
    names.push_back(d.name + "_distal");
  }
  return names;
}

void writeTrialCsv(std::ostream& out, const TrialRecord& r, const HandParameters& hand) {
  out << "t,phase";
  for (const char* group :
       {"q", "u", "goal", "set_point", "tau_pid", "tau_gravity", "tau_coriolis"})
    for (int j = 1; j <= 3; ++j) out << ',' << group << j;
  out << ",hand_x,hand_y,hand_z,object_hx,object_hy,object_hz";
  for (const std::string& name : handAngleColumns(hand)) out << ',' << name;
  for (const std::string& name : r.regionNames) out << ",force_" << name;
  out << ",object_displacement,object_q";
  for (const std::string& name : r.regionNames) out << ",object_force_" << name;
  out << '\n';
  out << std::setprecision(9);
  for (const TrialSample& s : r.samples) {
    out << s.t << ',' << s.phase;
    for (const ArmAngles* v : {&s.q, &s.u, &s.goal, &s.setPoint, &s.torques.pid,
                               &s.torques.gravity, &s.torques.coriolis})
      for (double x : *v) out << ',' << x;
    for (double x : s.hand) out << ',' << x;
    for (double x : s.objectInHand) out << ',' << x;
    for (double x : s.handAngles) out << ',' << x;
    for (double x : s.regionForce) out << ',' << x;
    out << ',' << s.objectDisplacement << ',' << s.objectCoordinate;
    for (double x : s.objectRegionForce) out << ',' << x;
    out << '\n';
  }
}

void writeTrialDirectory(const std::string& dir, const TrialSpec& spec, const TrialRecord& r) {
  const fs::path d(dir);
  requireFreshDirectory(dir);
  fs::create_directories(d);
  std::ostringstream csv;
  writeTrialCsv(csv, r, spec.world.hand);
  writeFileAtomically((d / "timeseries.csv").string(), csv.str());
  const json record = {{"version", kVersion},
                       {"spec", trialSpecJson(spec)},
                       {"outcome", trialOutcomeJson(r.outcome)},
                       {"model", describeModel(spec.world, Camera{}, TableWorkspace{})}};
  writeFileAtomically((d / "trial.json").string(), record.dump(2) + "\n");
}

}  // namespace causact
