// Google Benchmark micro-benchmarks of the closed loop (not part of the test suite):
//   ./build/studies/causact_benchmarks
#include <benchmark/benchmark.h>

#include "biomech/arm_kinematics.h"
#include "control/optimal/optimal_movement.h"
#include "control/trial.h"
#include "objects/object_catalog.h"

namespace {

using namespace causact;

/// One evaluation of the equations of motion (the integrators' right-hand side).
void BM_EquationsOfMotion(benchmark::State& st) {
  const bool withCylinder = st.range(0) != 0;
  World world(WorldParameters{}, withCylinder ? makeObject("cylinder") : nullptr, {0.40, 0.0});
  SimTK::State s = world.restState();
  if (withCylinder) {
    // the hand's C closed around the cylinder: many taxels in contact
    const auto q = solvePalmCentre(world.body().arm(), world.body().hand(), {0.356, -0.044, 0.085});
    world.body().setArmAngles(s, *q);
  }
  double t = 0;
  for (auto _ : st) {
    s.updY()[0] += 1e-12;  // invalidate, as an integrator does
    s.setTime(t += 1e-6);
    world.system().realize(s, SimTK::Stage::Acceleration);
    benchmark::DoNotOptimize(s.getYDot()[0]);
  }
}
BENCHMARK(BM_EquationsOfMotion)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

/// A whole 2 s trial: world construction, integration, recording, classification.
void BM_Trial(benchmark::State& st) {
  TrialSpec spec;
  const ArmParameters arm;
  const HandParameters hand;
  if (st.range(0) == 0) {
    spec.object = "none";
    spec.schedule.goal = *solvePalmCentre(arm, hand, {0.38, -0.05, 0.25});
  } else {
    spec.object = "cylinder";
    spec.at = {0.40, 0.0};
    spec.schedule.goal = *solvePalmCentre(arm, hand, {0.356, -0.044, 0.085});
  }
  spec.integrator.kind = static_cast<IntegratorKind>(st.range(1));
  spec.integrator.fallback = std::nullopt;  // each integrator timed on its own
  for (auto _ : st) benchmark::DoNotOptimize(runTrial(spec).outcome.counters.steps);
  st.counters["realtime_factor"] =
      benchmark::Counter(spec.duration * st.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Trial)
    ->ArgsProduct({{0, 1}, {0, 1}})  // {free, contact} × {cvode, cpodes}
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

/// The optimal-trajectory baseline's solve: 50 intervals over 2 s from the rest posture at rest
/// to a posture over the table, effort (0) or torque change (1).
void BM_OptimalSolve(benchmark::State& st) {
  const World world(WorldParameters{}, nullptr, {0.40, 0.0});
  const optimal::RigidArmModel model = optimal::RigidArmModel::fromBody(world.body());
  optimal::MovementTarget target;
  target.start = model.rest;
  target.duration = 2.0;
  target.end = *solvePalmCentre(world.body().arm(), world.body().hand(), {0.38, -0.05, 0.10});
  const auto cost = st.range(0) == 0 ? optimal::OptimalCost::Effort : optimal::OptimalCost::TorqueChange;
  int iterations = 0;
  for (auto _ : st) {
    optimal::OptimalMovement movement(model, cost, target, PidGains{}.torqueLimit, 50);
    const optimal::SolveResult& r = movement.solve();
    if (!r.converged) st.SkipWithError(r.status.c_str());
    iterations = r.iterations;
  }
  st.counters["ipopt_iterations"] = iterations;
}
BENCHMARK(BM_OptimalSolve)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
