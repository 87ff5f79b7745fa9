// causact: the command line. Subcommands are thin; the work lives in the libraries.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "biomech/retina/camera.h"
#include "causact/version.h"
#include "studies/bench_command.h"
#include "studies/cli_errors.h"
#include "studies/curriculum_command.h"
#include "studies/evaluate_command.h"
#include "studies/model_description.h"
#include "studies/output_files.h"
#include "studies/perturbation_map.h"
#include "studies/scene_command.h"
#include "studies/train_command.h"
#include "studies/trial_files.h"

namespace {

using namespace causact;

int run(int argc, char** argv) {
  CLI::App app{"causact: effect-based motor learning on a simulated arm and tactile hand "
               "(Lee-Hand & Knott 2015)"};
  app.set_version_flag("--version", std::string(kVersion));
  app.require_subcommand(1);

  bool describeJson = false;
  CLI::App* describe = app.add_subcommand("describe", "Print the model: arm, hand, taxels, objects, eye");
  describe->add_flag("--json", describeJson, "Print JSON instead of text");

  SceneRequest scene;
  std::string at, arm, size;
  CLI::App* sceneCmd =
      app.add_subcommand("scene", "Render a lit, shaded picture of the arm, hand and object to PNG");
  sceneCmd->add_option("--out", scene.out, "PNG file to write (a .json sidecar is written beside it)")
      ->required();
  sceneCmd->add_option("--object", scene.object, "cylinder, lever, door, plates or none")
      ->capture_default_str();
  sceneCmd->add_option("--at", at, "Object location X,Y on the table [m] (default 0.35,0)");
  sceneCmd->add_option("--view", scene.view,
                       "eye (the retina's viewpoint), side, or top (above the object)")
      ->capture_default_str();
  sceneCmd->add_option("--arm", arm, "Arm angles Q1,Q2,Q3 [rad] (default: rest posture)");
  sceneCmd->add_option("--size", size, "Image size W,H [px] (default 800,600)");
  sceneCmd->add_option("--trial", scene.trial,
                       "Directory written by `causact trial`: draw its object, arm and hand as recorded");
  sceneCmd->add_option("--time", scene.time,
                       "With --trial: time of the sample to draw [s] (default: the last)");
  sceneCmd->add_flag("--overwrite", scene.overwrite, "Replace an existing output file");

  TrialSpec trial;
  std::string trialAt = "0.35,0", goal, perturb, integrator = "cvode", fallback = "rkmerson", trialOut;
  CLI::App* trialCmd = app.add_subcommand(
      "trial", "Run one closed-loop trial; write timeseries.csv and trial.json into --out");
  trialCmd->add_option("--object", trial.object, "cylinder, lever, door, plates or none")
      ->capture_default_str();
  trialCmd->add_option("--at", trialAt, "Object location X,Y on the table [m]")->capture_default_str();
  trialCmd->add_option("--goal", goal, "Goal arm angles Q1,Q2,Q3 [rad]")->required();
  trialCmd->add_option("--perturb", perturb,
                       "Perturbation D1,D2,D3 [rad], or two separated by ';' (Algorithm 3)");
  trialCmd->add_option("--integrator", integrator, "cvode, cpodes or rkmerson")->capture_default_str();
  trialCmd->add_option("--fallback", fallback,
                       "Integrator that runs the trial again if the first fails: cvode, cpodes, "
                       "rkmerson or none")
      ->capture_default_str();
  trialCmd->add_option("--duration", trial.duration, "Trial length [s]")->capture_default_str();
  trialCmd->add_option("--accuracy", trial.integrator.accuracy, "Relative tolerance")
      ->capture_default_str();
  trialCmd->add_option("--removal-distance", trial.schedule.removalDistance,
                       "Hand-to-target distance d that removes the last perturbation [m]")
      ->capture_default_str();
  trialCmd->add_option("--reach-tolerance", trial.schedule.reachTolerance,
                       "Joint-angle error at which a perturbed posture counts as reached [rad]")
      ->capture_default_str();
  trialCmd->add_option("--settle-speed", trial.schedule.settleSpeed,
                       "Joint speed below which the arm is at rest [rad/s]")
      ->capture_default_str();
  trialCmd->add_option("--settle-ends-last", trial.schedule.settleEndsLast,
                       "Whether rest also ends the last perturbation, not only a Δ1 before Δ2")
      ->capture_default_str();
  trialCmd->add_option("--settle-time", trial.schedule.settleTime,
                       "Time at rest that ends a perturbation short of its posture [s]")
      ->capture_default_str();
  trialCmd->add_option("--out", trialOut, "Directory to create (must not hold files)")->required();

  PerturbationMapSpec map;
  std::string mapAt = "0.35,0", mapGoal, mapValues = "-0.75,-0.5,-0.25,0,0.25,0.5,0.75", mapOut;
  CLI::App* mapCmd = app.add_subcommand(
      "map", "Run one trial per perturbation on a grid around a goal; write map.csv and map.json");
  mapCmd->add_option("--object", map.base.object, "cylinder, lever, door, plates or none")
      ->capture_default_str();
  mapCmd->add_option("--at", mapAt, "Object location X,Y on the table [m]")->capture_default_str();
  mapCmd->add_option("--goal", mapGoal, "Goal arm angles Q1,Q2,Q3 [rad]")->required();
  mapCmd->add_option("--values", mapValues,
                     "Values of each perturbation component [rad]; the grid is their cube")
      ->capture_default_str();
  mapCmd->add_option("--duration", map.base.duration, "Trial length [s]")->capture_default_str();
  mapCmd->add_option("--removal-distance", map.base.schedule.removalDistance,
                     "Hand-to-target distance d that removes the perturbation [m]")
      ->capture_default_str();
  mapCmd->add_option("--threads", map.threads, "Trials run at once (results do not depend on it)")
      ->capture_default_str();
  mapCmd->add_option("--out", mapOut, "Directory to create (must not hold files)")->required();

  BenchRequest bench;
  CLI::App* benchCmd = app.add_subcommand(
      "bench", "Time the standard trials under CVODE, CPodes and RK-Merson (median of repeats)");
  benchCmd->add_option("--json", bench.jsonPath, "Also write the results to this JSON file");
  benchCmd->add_option("--repeats", bench.repeats, "Runs per trial and integrator")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  benchCmd->add_option("--accuracy", bench.accuracy, "Relative tolerance for all integrators")
      ->capture_default_str()
      ->check(CLI::Range(1e-10, 1e-1));
  benchCmd->add_option("--training-trials", bench.trainingTrials,
                       "Also time this many trials of each stage trainer (0: skip)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  benchCmd->add_option("--models", bench.models,
                       "Reach model directory, to time the simple trainer too");

  TrainRequest train;
  CLI::App* trainCmd =
      app.add_subcommand("train", "Train a developmental stage: reach, simple or causative (Algorithms 1-3)");
  trainCmd->add_option("stage", train.stage, "reach, simple or causative")->required();
  trainCmd->add_option("--out", train.out, "Directory to create for the model and learning curve")
      ->required();
  trainCmd->add_option("--models", train.models, "Directory with the earlier stages' model (for simple and causative)");
  trainCmd->add_option("--config", train.config,
                       "default, smoke, or a JSON file {\"preset\": ..., overrides}")
      ->capture_default_str();
  trainCmd->add_option("--locations", train.locations, "Locations CSV name,x,y,set (default: built-in)");
  trainCmd->add_option("--seed", train.seed, "Random seed")->capture_default_str();
  trainCmd->add_option("--threads", train.threads,
                       "Worlds running each batch of trials (results do not depend on it)")
      ->capture_default_str();

  EvaluateRequest evaluate;
  std::string evalStages;
  CLI::App* evalCmd = app.add_subcommand(
      "evaluate", "Evaluate trained stages at the seen and unseen locations (summary.json, evaluation.csv)");
  evalCmd->add_option("--models", evaluate.models, "Directory with model.causact")->required();
  evalCmd->add_option("--out", evaluate.out, "Directory to create")->required();
  evalCmd->add_option("--locations", evaluate.locations, "Locations CSV name,x,y,set");
  evalCmd->add_option("--trials", evaluate.trials, "Trials per cell")->capture_default_str();
  evalCmd->add_option("--seed", evaluate.seed, "Seed of the location jitter")->capture_default_str();
  evalCmd->add_option("--threads", evaluate.threads, "Parallel workers (results do not depend on it)")
      ->capture_default_str();
  evalCmd->add_option("--stages", evalStages, "Comma-separated: reach,simple,causative (default: all trained)");

  CurriculumRequest curriculum;
  std::string curriculumStages;
  CLI::App* curriculumCmd = app.add_subcommand(
      "curriculum",
      "Train reach, then simple and causative side by side, evaluate them, draw Figure 7 (the main "
      "job)");
  curriculumCmd->add_option("--out", curriculum.out, "Directory to create")->required();
  curriculumCmd->add_option("--config", curriculum.config,
                            "Learner configuration: default, smoke, or a JSON file")
      ->capture_default_str();
  curriculumCmd->add_option("--seed", curriculum.seed, "Random seed")->capture_default_str();
  curriculumCmd->add_option("--threads", curriculum.threads,
                            "Worlds per training stage and evaluation threads (results do not "
                            "depend on it)")
      ->capture_default_str();
  curriculumCmd->add_option("--trials", curriculum.trials, "Evaluation trials per cell")
      ->capture_default_str();
  curriculumCmd->add_option("--stages", curriculumStages,
                            "Comma-separated subset of reach,simple,causative (default: all)");
  curriculumCmd->add_option("--models", curriculum.models,
                            "Start from the stages in this model directory");
  curriculumCmd->add_option("--locations", curriculum.locations,
                            "Locations CSV name,x,y,set (default: built-in)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }

  try {
    if (*describe) {
      const auto model = describeModel(WorldParameters{}, Camera{}, TableWorkspace{});
      std::cout << (describeJson ? model.dump(2) + "\n" : formatModel(model));
      return kExitOk;
    }
    if (*sceneCmd) {
      if (!scene.trial.empty() && (sceneCmd->count("--object") > 0 || !at.empty()))
        throw BadInput("--trial: the object and its placement come from the record; drop --object and --at");
      if (!at.empty()) {
        const auto v = parseNumberList(at, 2, "--at");
        scene.x = v[0];
        scene.y = v[1];
      }
      if (!arm.empty()) {
        const auto v = parseNumberList(arm, 3, "--arm");
        scene.arm = ArmAngles{v[0], v[1], v[2]};
      }
      if (!size.empty()) {
        const auto v = parseNumberList(size, 2, "--size");
        scene.width = static_cast<int>(v[0]);
        scene.height = static_cast<int>(v[1]);
      }
      runScene(scene);
      std::cout << "wrote " << scene.out << "\n";
      return kExitOk;
    }
    if (*evalCmd) {
      std::stringstream ss(evalStages);
      std::string s;
      while (std::getline(ss, s, ','))
        if (!s.empty()) evaluate.stages.push_back(s);
      runEvaluate(evaluate);
      return kExitOk;
    }
    if (*trainCmd) {
      runTrain(train);
      return kExitOk;
    }
    if (*curriculumCmd) {
      std::stringstream ss(curriculumStages);
      std::string s;
      while (std::getline(ss, s, ','))
        if (!s.empty()) curriculum.stages.push_back(s);
      runCurriculum(curriculum);
      return kExitOk;
    }
    if (*benchCmd) {
      if (!bench.jsonPath.empty() && std::filesystem::exists(bench.jsonPath))
        throw BadInput("--json: '" + bench.jsonPath + "' exists; choose a new file");
      const auto result = runBench(bench);
      std::cout << formatBench(result);
      if (!bench.jsonPath.empty()) {
        std::ofstream(bench.jsonPath) << result.dump(2) << "\n";
        std::cout << "wrote " << bench.jsonPath << "\n";
      }
      return kExitOk;
    }
    if (*mapCmd) {
      const auto at = parseNumberList(mapAt, 2, "--at");
      map.base.at = {at[0], at[1]};
      const auto g = parseNumberList(mapGoal, 3, "--goal");
      map.base.schedule.goal = {g[0], g[1], g[2]};
      map.values = parseNumberList(
          mapValues, 1 + std::count(mapValues.begin(), mapValues.end(), ','), "--values");
      try {
        validatePerturbationMapSpec(map);
      } catch (const std::invalid_argument& e) {
        throw BadInput(std::string("map: ") + e.what());
      }
      requireFreshDirectory(mapOut);  // before the trials run, not after
      const auto cells = runPerturbationMap(map);
      const auto summary = writePerturbationMap(mapOut, map, cells);
      std::cout << cells.size() << " perturbations:";
      for (const auto& [label, v] : summary["outcomes"].items())
        std::cout << " " << label << " " << v["count"].get<int>();
      std::cout << "\nwrote " << mapOut << "/map.csv and map.json\n";
      return kExitOk;
    }
    if (*trialCmd) {
      const auto at = parseNumberList(trialAt, 2, "--at");
      trial.at = {at[0], at[1]};
      const auto g = parseNumberList(goal, 3, "--goal");
      trial.schedule.goal = {g[0], g[1], g[2]};
      if (!perturb.empty()) {
        std::stringstream ss(perturb);
        std::string part;
        while (std::getline(ss, part, ';')) {
          const auto d = parseNumberList(part, 3, "--perturb");
          trial.schedule.perturbations.push_back({d[0], d[1], d[2]});
        }
      }
      try {
        trial.integrator.kind = parseIntegratorKind(integrator);
        validateTrialSpec(trial);
      } catch (const std::invalid_argument& e) {
        throw BadInput(std::string("trial: ") + e.what());
      }
      try {
        trial.integrator.fallback = fallback == "none"
                                        ? std::nullopt
                                        : std::optional<IntegratorKind>(parseIntegratorKind(fallback));
      } catch (const std::invalid_argument&) {
        throw BadInput("trial: --fallback: unknown integrator '" + fallback +
                       "' (expected cvode, cpodes, rkmerson or none)");
      }
      requireFreshDirectory(trialOut);  // before the trial runs, not after
      const TrialRecord record = runTrial(trial);
      writeTrialDirectory(trialOut, trial, record);
      const TrialOutcome& o = record.outcome;
      std::cout << "tactile " << toString(o.tactile.winner) << " (score " << o.tactile.score
                << "), event "
                << (o.event.event ? toString(*o.event.event) : std::string("none")) << " (score "
                << o.event.score << ")"
                << (o.failure.empty() ? std::string() : ", failure: " + o.failure)
                << (o.fallbackReason.empty()
                        ? std::string()
                        : std::string(", integrated by ") + toString(o.integrator) +
                              " after " + toString(trial.integrator.kind) + " failed")
                << "\n"
                << "wrote " << trialOut << "/timeseries.csv and trial.json\n";
      return kExitOk;
    }
  } catch (const BadInput& e) {
    std::cerr << "causact: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "causact: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
