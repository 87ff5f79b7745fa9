// The trial runner: world + PID + perturbation schedule + integrator → record.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "biomech/arm_kinematics.h"
#include "biomech/workspace.h"
#include "control/trial.h"
#include "objects/object_catalog.h"

namespace causact {

using namespace SimTK;

namespace {

bool finite3(const ArmAngles& a) {
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

void validateObjectName(const std::string& object) {
  if (object == "none") return;
  const auto names = objectNames();
  if (std::find(names.begin(), names.end(), object) != names.end()) return;
  std::string valid;
  for (const auto& n : names) valid += n + ", ";
  throw std::invalid_argument("object: unknown object '" + object + "' (valid: " + valid + "none)");
}

void validatePlacement(const TablePlacement& at) {
  const TableWorkspace ws;
  if (!std::isfinite(at.x) || !std::isfinite(at.y) || !ws.contains(at.x, at.y))
    throw std::invalid_argument("at: location (" + fmt(at.x) + ", " + fmt(at.y) +
                                ") is out of reach; the reachable region is " + ws.describe());
}

void validateTrialSpec(const TrialSpec& spec) {
  if (spec.command && spec.feedforward != FeedforwardKind::None)
    throw std::invalid_argument("feedforward: a trial with a command takes no feed-forward");
  validateObjectName(spec.object);
  if (spec.object != "none") validatePlacement(spec.at);
  const ArmParameters& arm = spec.world.arm;
  const ArmAngles& g = spec.schedule.goal;
  if (!finite3(g)) throw std::invalid_argument("goal: not a finite number");
  const char* joint[3] = {"shoulder azimuth", "shoulder pitch", "elbow flexion"};
  for (int j = 0; j < 3; ++j)
    if (g[j] < arm.range[j].low || g[j] > arm.range[j].high)
      throw std::invalid_argument("goal: " + std::string(joint[j]) + " " + fmt(g[j]) +
                                  " rad is outside the joint range [" + fmt(arm.range[j].low) +
                                  ", " + fmt(arm.range[j].high) + "]");
  if (spec.schedule.perturbations.size() > 2)
    throw std::invalid_argument("perturb: at most two perturbations (Δ1;Δ2)");
  for (std::size_t k = 0; k < spec.schedule.perturbations.size(); ++k) {
    const ArmAngles& d = spec.schedule.perturbations[k];
    if (!finite3(d)) throw std::invalid_argument("perturb: not a finite number");
    for (int j = 0; j < 3; ++j) {
      const double to = g[j] + d[j];
      if (to < arm.range[j].low - kGoalMargin || to > arm.range[j].high + kGoalMargin)
        throw std::invalid_argument(
            "perturb: Δ" + std::to_string(k + 1) + " puts the " + joint[j] + " goal at " + fmt(to) +
            " rad, more than " + fmt(kGoalMargin) + " rad outside its joint range [" +
            fmt(arm.range[j].low) + ", " + fmt(arm.range[j].high) + "]");
    }
  }
  if (!(spec.duration > 0 && spec.duration <= 60))
    throw std::invalid_argument("duration: must lie in (0, 60] s, got " + fmt(spec.duration));
  if (!(spec.sampleInterval > 0 && spec.sampleInterval <= spec.duration))
    throw std::invalid_argument("sample interval: must lie in (0, duration]");
  if (!(spec.schedule.removalDistance >= 0))
    throw std::invalid_argument("removal distance: must be ≥ 0");
  if (!(spec.schedule.reachTolerance > 0))
    throw std::invalid_argument("reach tolerance: must be > 0");
  if (!(spec.schedule.settleSpeed >= 0))
    throw std::invalid_argument("settle speed: must be ≥ 0");
  if (!(spec.schedule.settleTime > 0))
    throw std::invalid_argument("settle time: must be > 0");
  if (!(spec.integrator.accuracy > 0 && spec.integrator.accuracy <= 0.1))
    throw std::invalid_argument("accuracy: must lie in (0, 0.1], got " + fmt(spec.integrator.accuracy));
}

namespace {

// One integration of the trial with spec.integrator.kind, no fallback.
TrialRecord runTrialOnce(const TrialSpec& spec) {
  const PerturbationSchedule& schedule = spec.schedule;
  auto slot = std::make_shared<WitnessSlot>();
  PidController* pid = nullptr;  // owned by its Force::Custom
  const Force::Gravity* gravity = nullptr;  // set once the world is built; read in the trial
  World world(spec.world, spec.object == "none" ? nullptr : makeObject(spec.object), spec.at,
              [&](MultibodySystem& system, GeneralForceSubsystem& forces, const ArmHand& body) {
                PidController::Feedforward extra =
                    spec.command
                        ? PidController::Feedforward([command = spec.command, &body](const State& s) {
                            return command->torque(s.getTime(), body.armAngles(s), body.armRates(s));
                          })
                        : makeFeedforward(spec.feedforward, system.getMatterSubsystem(), gravity,
                                          body, pid);
                pid = new PidController(system.getMatterSubsystem(), body, spec.pid, std::move(extra));
                Force::Custom(forces, pid);
                addWitnessTrigger(system, slot);
              });
  gravity = world.gravity();
  const ArmHand& body = world.body();
  const SceneObject* object = world.object();
  const MultibodySystem& system = world.system();

  State state = world.restState();
  const Vec3 target = [&] {
    if (object) return object->referencePoint(state);
    const auto p = palmCentreAt(body.arm(), body.hand(), schedule.goal);
    return Vec3(p[0], p[1], p[2]);
  }();
  int phase = 0;
  auto handToTarget = [&](const State& s) { return (body.palmCentre(s) - target).norm(); };
  slot->witness = [&](const State& s) {
    return schedule.witness(phase, body.armAngles(s), handToTarget(s));
  };

  TrialRecord record;
  TrialOutcome& out = record.outcome;
  for (const SkinRegion& r : body.taxels().regions) record.regionNames.push_back(r.name);

  // Leaves the current phase (forced: after a witness crossing, or settled),
  // then any phases whose end condition already holds.
  double restSince = -1;  // first sample of the current run at rest in this phase [s], −1: moving
  auto switchPhase = [&](State& s, bool forced, bool settled) {
    system.realize(s, Stage::Position);
    while (!schedule.isFinal(phase) && (forced || slot->value(s) <= 0)) {
      const ArmAngles q = body.armAngles(s);
      const double distance = handToTarget(s);
      out.switchTimes.push_back(s.getTime());
      out.switchDistances.push_back(distance);
      out.switchAngles.push_back(q);
      out.switchCauses.push_back(settled ? PhaseEnd::kSettled
                                 : schedule.endedByPosture(phase, q, distance) ? PhaseEnd::kPosture
                                                                               : PhaseEnd::kDistance);
      ++phase;
      // only the first goal is filtered (PidGains::setPointOmega): later ones are jumped to
      pid->jumpToGoal(s, schedule.activeGoal(phase));
      system.realize(s, Stage::Position);
      forced = settled = false;
      restSince = -1;
    }
  };
  // Whether the arm, at a sample, has been at rest for the schedule's settle time.
  auto settledAt = [&](const TrialSample& x) {
    if (!schedule.mayEndAtRest(phase)) return false;
    const double speed = std::sqrt(x.u[0] * x.u[0] + x.u[1] * x.u[1] + x.u[2] * x.u[2]);
    if (speed >= schedule.settleSpeed) {
      restSince = -1;
      return false;
    }
    if (restSince < 0) restSince = x.t;
    return x.t - restSince >= schedule.settleTime - 1e-9;
  };

  pid->setGoal(state, schedule.activeGoal(0));
  switchPhase(state, false, false);
  system.realize(state, Stage::Acceleration);

  const std::vector<MobilizedBodyIndex> targetBodies =
      object ? object->bodies() : std::vector<MobilizedBodyIndex>{};
  std::vector<TactileFrame> touchFrames;
  std::vector<DisplacementSample> displacement;
  // A sample reads positions, rates, the controller's torque and the contact forces: all
  // computed by Stage::Dynamics; the accelerations are not read.
  auto recordSample = [&](const State& s) {
    system.realize(s, Stage::Dynamics);
    TrialSample x;
    x.t = s.getTime();
    x.phase = phase;
    x.q = body.armAngles(s);
    x.u = body.armRates(s);
    x.goal = pid->getGoal(s);
    x.setPoint = pid->getSetPoint(s);
    x.torques.pid = pid->calcTorque(s);
    x.torques.gravity = calcGravityTorque(world.matter(), world.gravity(), body, s);
    x.torques.coriolis = calcCoriolisTorque(world.matter(), body, s);
    const Vec3 hand = body.palmCentre(s);
    x.hand = {hand[0], hand[1], hand[2]};
    x.handAngles = body.handAngles(s);
    if (object) {
      const Vec3 p_H = ~body.palm().getBodyTransform(s) * object->referencePoint(s);
      x.objectInHand = {p_H[0], p_H[1], p_H[2]};
    }
    auto [skin, touch] = world.taxels().readAllAndTouching(s, targetBodies);
    x.regionForce = std::move(skin.regionForce);
    x.objectRegionForce = touch.regionForce;
    x.objectDisplacement = object ? object->displacement(s) : 0.0;
    x.objectCoordinate = object ? object->coordinate(s) : 0.0;
    record.samples.push_back(std::move(x));
    touchFrames.push_back(std::move(touch));
    displacement.push_back({s.getTime(), record.samples.back().objectDisplacement});
  };

  std::unique_ptr<LoopIntegrator> integ = makeLoopIntegrator(system, spec.integrator, slot);
  integ->initialize(state);
  recordSample(integ->state());

  const int n = static_cast<int>(std::floor(spec.duration / spec.sampleInterval + 1e-9));
  for (int k = 1; k <= n && out.failure.empty(); ++k) {
    const double tk = k * spec.sampleInterval;
    while (true) {
      const AdvanceResult r = integ->advanceTo(tk);
      if (r.kind == AdvanceResult::Failed) {
        out.failure = r.diverged ? TrialFailure::kDiverged : TrialFailure::kIntegrator;
        out.failureMessage = r.message;
        break;
      }
      if (r.kind == AdvanceResult::WitnessCrossed) {
        switchPhase(integ->updState(), true, false);
        integ->reinitialize();
        continue;
      }
      recordSample(integ->state());
      if (settledAt(record.samples.back())) {
        switchPhase(integ->updState(), true, true);
        integ->reinitialize();
      }
      break;
    }
    if (spec.stopAtFullTouch && out.failure.empty() &&
        touchScore(body.taxels().regions, touchFrames.back(), spec.tactile) >= 1.0)
      break;
  }

  out.integrator = spec.integrator.kind;
  out.endTime = record.samples.back().t;
  out.counters = integ->counters();
  out.tactile = classifyTactile(body.taxels().regions, touchFrames, spec.tactile);
  out.firstContactTime = out.tactile.firstContactTime;
  out.event = recognizeEvent(object ? object->affordedEvent() : std::nullopt, displacement,
                             spec.recognition);
  return record;
}

}  // namespace

TrialRecord runTrial(const TrialSpec& spec) {
  validateTrialSpec(spec);
  TrialRecord first = runTrialOnce(spec);
  const auto& fallback = spec.integrator.fallback;
  if (first.outcome.failure.empty() || !fallback || *fallback == spec.integrator.kind)
    return first;
  TrialSpec again = spec;
  again.integrator.kind = *fallback;
  TrialRecord second = runTrialOnce(again);
  // both failed: the run that got further is the record (a stiff stall may stop RK-Merson
  // before CVODE)
  if (!second.outcome.failure.empty() && second.outcome.endTime < first.outcome.endTime)
    return first;
  second.outcome.fallbackReason = std::string(toString(spec.integrator.kind)) + " " +
                                  first.outcome.failure + ": " + first.outcome.failureMessage;
  return second;
}

}  // namespace causact
