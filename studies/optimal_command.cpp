#include "studies/optimal_command.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "causact/version.h"
#include "control/optimal/optimal_replay.h"
#include "studies/cli_errors.h"
#include "studies/learned_trial.h"
#include "studies/output_files.h"
#include "studies/staged_directory.h"
#include "studies/trial_files.h"

namespace causact {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct OptimalRequest {
  std::string from, out;
  std::string cost = "effort";
  int intervals = 50;
  std::string matchVelocity = "auto";
};

json vec3(const Eigen::Vector3d& v) { return json::array({v[0], v[1], v[2]}); }
json arm(const ArmAngles& a) { return json::array({a[0], a[1], a[2]}); }


/// The optimal trajectory every `dt` from 0 to T in the trial's columns that apply.
std::string optimalCsv(const optimal::OptimalMovement& m, double dt) {
  const optimal::RigidArmModel& model = m.problem().model();
  std::ostringstream csv;
  csv << "t";
  for (const char* group : {"q", "u", "tau_pid", "tau_gravity", "tau_coriolis"})
    for (int j = 1; j <= 3; ++j) csv << ',' << group << j;
  csv << ",hand_x,hand_y,hand_z\n" << std::setprecision(9);
  const double T = m.trajectory().duration();
  const int n = static_cast<int>(std::floor(T / dt + 1e-9));
  for (int k = 0; k <= n + 1; ++k) {
    const double t = k <= n ? k * dt : T;
    if (k == n + 1 && std::abs(n * dt - T) < 1e-12) break;
    const Eigen::Vector3d q = m.angles(t), u = m.rates(t), tau = m.torque(t);
    const Eigen::Vector3d g = optimal::calcGravityForce<double>(model, q);
    const Eigen::Vector3d c = -optimal::calcVelocityTerms<double>(model, q, u);  // −C, as a trial
    const Eigen::Vector3d p = optimal::calcPalmCentre<double>(model, q);
    csv << t;
    for (const Eigen::Vector3d* v : {&q, &u, &tau, &g, &c})
      for (int j = 0; j < 3; ++j) csv << ',' << (*v)[j];
    csv << ',' << p[0] << ',' << p[1] << ',' << p[2] << '\n';
  }
  return csv.str();
}

json replayJson(const TrialRecord& r, const LearnedTrial& learned,
                const optimal::OptimalMovement& movement) {
  const std::string cls = toString(r.outcome.tactile.winner);
  const std::optional<std::string> event =
      r.outcome.event.event ? std::optional<std::string>(toString(*r.outcome.event.event)) : std::nullopt;
  const bool same = givesLearnedOutcome(learned, r);
  // how closely the replay followed the plan: at the sample nearest the plan's end
  const double T = movement.trajectory().duration();
  const TrialSample* end = &r.samples.front();
  for (const TrialSample& x : r.samples)
    if (std::abs(x.t - T) < std::abs(end->t - T)) end = &x;
  const Eigen::Vector3d q = movement.angles(T);
  const Eigen::Vector3d planned = optimal::calcPalmCentre<double>(movement.problem().model(), q);
  const Eigen::Vector3d hand(end->hand[0], end->hand[1], end->hand[2]);
  return {{"tactile", cls},
          {"event", event ? json(*event) : json(nullptr)},
          {"at_plan_end",
           {{"t_s", end->t},
            {"palm_miss_m", (hand - planned).norm()},
            {"angle_error_rad", {end->q[0] - q[0], end->q[1] - q[1], end->q[2] - q[2]}}}},
          {"first_contact_s", r.outcome.firstContactTime},
          {"failure", r.outcome.failure.empty() ? json(nullptr) : json(r.outcome.failure)},
          {"same_outcome_as_learned", same}};
}

void runOptimal(const OptimalRequest& r) {
  const auto cost = optimal::parseOptimalCost(r.cost);
  if (!cost) throw BadInput("--cost: must be effort or torque-change");
  if (r.intervals < 4 || r.intervals > 2000) throw BadInput("--intervals: must lie in [4, 2000]");
  const VelocityMatch vm = r.matchVelocity == "yes"  ? VelocityMatch::Yes
                           : r.matchVelocity == "no" ? VelocityMatch::No
                                                     : VelocityMatch::Auto;
  const LearnedTrial learned = readLearnedTrial(r.from);
  StagedDirectory staged(r.out);  // checked and made before Ipopt runs
  const optimal::RigidArmModel model =
      optimal::RigidArmModel::fromBody(ArmHand(learned.spec.world.arm, learned.spec.world.hand),
                                       learned.spec.world.gravityAcceleration);
  const TrialMatch match = matchLearnedTrial(learned, model, vm);
  std::shared_ptr<optimal::OptimalMovement> movement;
  try {
    movement = std::make_shared<optimal::OptimalMovement>(model, *cost, match.target,
                                                          learned.spec.pid.torqueLimit, r.intervals);
  } catch (const std::invalid_argument& e) {
    throw BadInput(std::string("--from: ") + e.what());
  }
  const optimal::SolveResult& solved = movement->solve();

  const fs::path out = staged.path();
  json replays;
  for (optimal::ReplayMode mode : {optimal::ReplayMode::OpenLoop, optimal::ReplayMode::Tracking}) {
    const TrialSpec spec = optimal::makeReplaySpec(learned.spec, movement, mode);
    const TrialRecord record = runTrial(spec);
    const std::string name = std::string("replay_") + (mode == optimal::ReplayMode::OpenLoop ? "open_loop" : "tracking");
    writeTrialDirectory((out / name).string(), spec, record);
    replays[optimal::toString(mode)] = replayJson(record, learned, *movement);
    replays[optimal::toString(mode)]["dir"] = name;
  }
  writeFileAtomically((out / "timeseries.csv").string(),
                      optimalCsv(*movement, learned.spec.sampleInterval));
  const auto [learnedEffort, learnedChange] = calcLearnedCosts(learned, match.contactSample);
  json via = json::array();
  for (std::size_t i = 0; i < match.target.viaTimes.size(); ++i)
    via.push_back({{"t_s", match.target.viaTimes[i]}, {"arm_rad", arm(match.target.viaPostures[i])}});
  const optimal::HermiteSimpson& nlp = movement->transcription();
  json record = {
      {"version", kVersion},
      {"from", r.from},
      {"problem",
       {{"method", "separated Hermite-Simpson collocation (Kelly 2017), Ipopt, limited-memory Hessian"},
        {"hand", "held rigid at its rest posture"},
        {"start_rad", arm(match.target.start)},
        {"end_rad", arm(match.target.end)},
        {"duration_s", match.target.duration},
        {"via", via},
        {"palm_velocity_matched", match.velocityMatched},
        {"end_palm_velocity_m_s",
         match.target.endPalmVelocity ? vec3(*match.target.endPalmVelocity) : json(nullptr)},
        {"torque_limit_n_m", learned.spec.pid.torqueLimit},
        {"notes", match.notes},
        {"variables", nlp.variables()},
        {"constraints", nlp.constraints()},
        {"jacobian_nonzeros", nlp.jacobianNonzeros()}}},
      {"cost", r.cost},
      {"intervals", r.intervals},
      {"ipopt",
       {{"status", solved.status},
        {"converged", solved.converged},
        {"iterations", solved.iterations},
        {"objective", solved.objective},
        {"constraint_violation", solved.constraintViolation},
        {"solve_wall_s", solved.wallSeconds}}},
      {"costs",
       {{"optimal_effort", movement->effortCost()},
        {"optimal_torque_change", movement->torqueChangeCost()},
        {"learned_effort", learnedEffort},
        {"learned_torque_change", learnedChange}}},
      {"learned", {{"tactile", learned.tactileClass}, {"event", learned.event ? json(*learned.event) : json(nullptr)}}},
      {"replays", replays}};
  writeFileAtomically((out / "optimal.json").string(), record.dump(2) + "\n");
  staged.commit();
  std::cout << std::fixed << std::setprecision(3) << r.cost << " over " << match.target.duration
            << " s" << (match.velocityMatched ? " (palm velocity matched)" : "") << ": Ipopt "
            << solved.status << " in " << solved.iterations << " iterations, "
            << solved.wallSeconds << " s; cost learned/optimal "
            << (*cost == optimal::OptimalCost::Effort ? learnedEffort / movement->effortCost()
                                                      : learnedChange / movement->torqueChangeCost())
            << "; replays: open loop " << replays["open-loop"]["tactile"].get<std::string>()
            << ", tracking " << replays["tracking"]["tactile"].get<std::string>() << "\nwrote "
            << r.out << "\n";
}

}  // namespace

void addOptimalCommand(CLI::App& app) {
  auto r = std::make_shared<OptimalRequest>();
  CLI::App* cmd = app.add_subcommand(
      "optimal",
      "The optimal movement matched to a recorded trial (collocation with Ipopt), replayed in the "
      "world open loop and tracking");
  cmd->add_option("--from", r->from, "Directory written by `causact trial`")->required();
  cmd->add_option("--cost", r->cost, "effort (∫Στ²) or torque-change (∫Στ̇²)")
      ->capture_default_str()
      ->check(CLI::IsMember({"effort", "torque-change"}));
  cmd->add_option("--out", r->out, "Directory to create")->required();
  cmd->add_option("--intervals", r->intervals, "Collocation intervals")
      ->capture_default_str()
      ->check(CLI::Range(4, 2000));
  cmd->add_option("--match-velocity", r->matchVelocity,
                  "Match the palm velocity at contact: auto (strikes and objects with an event), "
                  "yes, no")
      ->capture_default_str()
      ->check(CLI::IsMember({"auto", "yes", "no"}));
  cmd->callback([r] { runOptimal(*r); });
}

}  // namespace causact
