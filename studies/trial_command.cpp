#include "studies/trial_command.h"

#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "control/feedforward.h"
#include "control/loop_integrator.h"
#include "control/trial.h"
#include "studies/cli_errors.h"
#include "studies/cli_options.h"
#include "studies/output_files.h"
#include "studies/staged_directory.h"
#include "studies/trial_files.h"

namespace causact {

namespace {

/// The command line's view of a trial: the spec, and what CLI11 parses into lists first.
struct TrialArguments {
  TrialSpec spec;
  std::vector<double> at{0.35, 0.0};
  std::vector<double> goal;
  std::vector<std::string> perturbations;  ///< "D1,D2,D3" each
  std::string integrator = "cvode";
  std::string fallback = "rkmerson";
  std::string feedforward = "none";
  double gainScale = 1.0;  ///< multiplies the PID's kp, ki and kd
  std::string out;
};

/// One line: the tactile class and event with their scores, any failure, and the integrator
/// that made the record if the first one failed.
std::string describeOutcome(const TrialSpec& spec, const TrialOutcome& o) {
  std::ostringstream line;
  line << "tactile " << toString(o.tactile.winner) << " (score " << o.tactile.score
       << "), event " << (o.event.event ? toString(*o.event.event) : std::string("none"))
       << " (score " << o.event.score << ")";
  if (!o.failure.empty()) line << ", failure: " << o.failure;
  if (!o.fallbackReason.empty())
    line << ", integrated by " << toString(o.integrator) << " after "
         << toString(spec.integrator.kind) << " failed";
  return line.str();
}

void runTrialCommand(TrialArguments& a) {
  TrialSpec& trial = a.spec;
  trial.at = {a.at[0], a.at[1]};
  trial.schedule.goal = {a.goal[0], a.goal[1], a.goal[2]};
  for (const std::string& part : a.perturbations) {
    const auto d = parseNumberList(part, 3, "--perturb");
    trial.schedule.perturbations.push_back({d[0], d[1], d[2]});
  }
  trial.integrator.kind = parseIntegratorKind(a.integrator);  // checked by CLI11
  trial.feedforward = *parseFeedforwardKind(a.feedforward);  // checked by CLI11
  trial.pid.scaleFeedback(a.gainScale);
  trial.integrator.fallback = a.fallback == "none"
                                  ? std::nullopt
                                  : std::optional<IntegratorKind>(parseIntegratorKind(a.fallback));
  try {
    validateTrialSpec(trial);
  } catch (const std::invalid_argument& e) {
    throw asFlagError(e);
  }
  StagedDirectory out(a.out);  // checked and made before the trial runs
  const TrialRecord record = runTrial(trial);
  writeTrialDirectory(out.path().string(), trial, record);
  out.commit();
  std::cout << describeOutcome(trial, record.outcome) << "\n"
            << "wrote " << a.out << "/timeseries.csv and trial.json\n";
}

}  // namespace

void addTrialCommand(CLI::App& app) {
  auto a = std::make_shared<TrialArguments>();
  TrialSpec& trial = a->spec;
  CLI::App* cmd = app.add_subcommand(
      "trial", "Run one closed-loop trial; write timeseries.csv and trial.json into --out");
  addObjectChoice(*cmd, "--object", trial.object);
  addNumberList(*cmd, "--at", a->at, 2, "Object location X,Y on the table [m]")
      ->capture_default_str();
  addNumberList(*cmd, "--goal", a->goal, 3, "Goal arm angles Q1,Q2,Q3 [rad]")->required();
  cmd->add_option("--perturb", a->perturbations,
                  "Perturbation D1,D2,D3 [rad], or two separated by ';' (Algorithm 3)")
      ->delimiter(';');
  const std::vector<std::string> kinds{"cvode", "cpodes", "rkmerson"};
  std::vector<std::string> fallbacks = kinds;
  fallbacks.push_back("none");
  cmd->add_option("--integrator", a->integrator, "cvode, cpodes or rkmerson")
      ->check(CLI::IsMember(kinds))
      ->capture_default_str();
  cmd->add_option("--fallback", a->fallback,
                  "Integrator that runs the trial again if the first fails: cvode, cpodes, "
                  "rkmerson or none")
      ->check(CLI::IsMember(fallbacks))
      ->capture_default_str();
  std::vector<std::string> feedforwards;
  for (FeedforwardKind k : kFeedforwardKinds) feedforwards.push_back(toString(k));
  cmd->add_option("--feedforward", a->feedforward,
                  "Model-based torque added to the PID: none, gravity, velocity (Coriolis and "
                  "centrifugal), gravity+velocity, or computed-torque")
      ->check(CLI::IsMember(feedforwards))
      ->capture_default_str();
  cmd->add_option("--gain-scale", a->gainScale, "Factor on the PID's kp, ki and kd")
      ->check(CLI::Range(0.1, 10.0))
      ->capture_default_str();
  cmd->add_option("--duration", trial.duration, "Trial length [s]")->capture_default_str();
  cmd->add_option("--accuracy", trial.integrator.accuracy, "Relative tolerance")
      ->capture_default_str();
  cmd->add_option("--removal-distance", trial.schedule.removalDistance,
                  "Hand-to-target distance d that removes the last perturbation [m]")
      ->capture_default_str();
  cmd->add_option("--reach-tolerance", trial.schedule.reachTolerance,
                  "Joint-angle error at which a perturbed posture counts as reached [rad]")
      ->capture_default_str();
  cmd->add_option("--settle-speed", trial.schedule.settleSpeed,
                  "Joint speed below which the arm is at rest [rad/s]")
      ->capture_default_str();
  cmd->add_option("--settle-ends-last", trial.schedule.settleEndsLast,
                  "Whether rest also ends the last perturbation, not only a Δ1 before Δ2")
      ->capture_default_str();
  cmd->add_option("--settle-time", trial.schedule.settleTime,
                  "Time at rest that ends a perturbation short of its posture [s]")
      ->capture_default_str();
  cmd->add_option("--out", a->out, "Directory to create (must not hold files)")->required();
  cmd->callback([a] { runTrialCommand(*a); });
}

}  // namespace causact
