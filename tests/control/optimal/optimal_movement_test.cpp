// An optimal movement matched to a recorded free reach: it converges, ends at the reach's
// posture, meets a palm velocity when asked, and its open-loop replay in the full world (the
// hand made as stiff as the optimizer holds it, no contact) ends within 1 cm of the optimizer's
// hand position, and so does the tracking replay with the learner's compliant hand.
#include <gtest/gtest.h>

#include <cmath>

#include "control/optimal/optimal_movement.h"
#include "control/optimal/optimal_replay.h"
#include "control/trial.h"

namespace causact::optimal {
namespace {

struct RecordedReach {
  TrialSpec spec;
  TrialRecord record;
};

/// A reach toward a posture over the empty table, recorded for 1 s.
const RecordedReach& recordedReach() {
  static const RecordedReach r = [] {
    RecordedReach out;
    out.spec.object = "none";
    out.spec.schedule.goal = {0.2, 1.2, 1.4};
    out.spec.duration = 1.0;
    out.record = runTrial(out.spec);
    return out;
  }();
  return r;
}

const TrialSample& sampleAt(const TrialRecord& r, double t) {
  const TrialSample* best = &r.samples.front();
  for (const TrialSample& s : r.samples)
    if (std::abs(s.t - t) < std::abs(best->t - t)) best = &s;
  return *best;
}

RigidArmModel armModel() {
  WorldParameters p;
  World world(p, nullptr, {0.35, 0.0});
  return RigidArmModel::fromBody(world.body(), p.gravityAcceleration);
}

TEST(OptimalMovement, MatchedToARecordedReachConvergesAndReplaysInTheWorld) {
  const RecordedReach& reach = recordedReach();
  const double T = 0.6;
  const TrialSample& at = sampleAt(reach.record, T);
  MovementTarget target;
  target.start = reach.spec.world.arm.rest;
  target.duration = at.t;
  target.end = at.q;
  const RigidArmModel model = armModel();
  auto movement = std::make_shared<OptimalMovement>(model, OptimalCost::Effort, target,
                                                    reach.spec.pid.torqueLimit, 50);
  const SolveResult& r = movement->solve();
  ASSERT_TRUE(r.converged) << r.status;
  EXPECT_LT(r.constraintViolation, 1e-6);
  const Eigen::Vector3d end = movement->angles(at.t);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(end[j], at.q[j], 1e-6) << j;
  const Eigen::Vector3d start = movement->rates(0.0);
  EXPECT_LT(start.norm(), 1e-9);
  for (int j = 0; j < 3; ++j)
    for (double t = 0; t <= at.t; t += 0.01)
      EXPECT_LE(std::abs(movement->torque(t)[j]), reach.spec.pid.torqueLimit[j] + 1e-6);
  EXPECT_NEAR(movement->effortCost(), r.objective, 1e-9 * r.objective);

  // Open loop, in the world whose hand is as the optimizer holds it: wrist and digit springs a
  // hundred times stiffer (with the compliant hand the open-loop replay drifts: the hand's own
  // motion changes the arm's dynamics, and nothing corrects it; tracking below does).
  TrialSpec replaySpec = makeReplaySpec(reach.spec, movement, ReplayMode::OpenLoop);
  replaySpec.world.hand.wristStiffness *= 100;
  for (DigitParameters& d : replaySpec.world.hand.digits) {
    d.baseStiffness *= 100;
    d.distalStiffness *= 100;
  }
  replaySpec.duration = at.t;
  const TrialRecord replay = runTrial(replaySpec);
  ASSERT_TRUE(replay.outcome.failure.empty()) << replay.outcome.failureMessage;
  const Eigen::Vector3d planned = calcPalmCentre<double>(model, end);
  const auto& hand = replay.samples.back().hand;
  const double miss =
      (planned - Eigen::Vector3d(hand[0], hand[1], hand[2])).norm();
  EXPECT_LT(miss, 0.01) << "open-loop replay ends " << miss << " m from the planned palm";
  // tracking the optimal path, with the compliant hand of the learner's world
  TrialSpec trackingSpec = makeReplaySpec(reach.spec, movement, ReplayMode::Tracking);
  trackingSpec.duration = at.t;
  const auto& tracked = runTrial(trackingSpec).samples.back().hand;
  EXPECT_LT((planned - Eigen::Vector3d(tracked[0], tracked[1], tracked[2])).norm(), 0.01);
}

// The torque-change cost with the palm's velocity at the end matched, as for a strike.
TEST(OptimalMovement, TorqueChangeMeetsAPalmVelocityAtTheEnd) {
  const RecordedReach& reach = recordedReach();
  const TrialSample& at = sampleAt(reach.record, 0.35);
  const RigidArmModel model = armModel();
  MovementTarget target;
  target.start = reach.spec.world.arm.rest;
  target.duration = at.t;
  target.end = at.q;
  const Eigen::Vector3d q(at.q[0], at.q[1], at.q[2]), u(at.u[0], at.u[1], at.u[2]);
  target.endPalmVelocity = calcPalmVelocity<double>(model, q, u);
  target.viaTimes = {0.15};
  const TrialSample& via = sampleAt(reach.record, 0.15);
  target.viaPostures = {via.q};
  OptimalMovement movement(model, OptimalCost::TorqueChange, target, reach.spec.pid.torqueLimit, 40);
  const SolveResult& r = movement.solve();
  ASSERT_TRUE(r.converged) << r.status;
  const Eigen::Vector3d v =
      calcPalmVelocity<double>(model, movement.angles(at.t), movement.rates(at.t));
  EXPECT_LT((v - *target.endPalmVelocity).norm(), 1e-6);
  EXPECT_LT((movement.angles(via.t) - Eigen::Vector3d(via.q[0], via.q[1], via.q[2])).norm(), 1e-6);
  EXPECT_NEAR(movement.torqueChangeCost(), r.objective, 1e-9 * r.objective);
}

}  // namespace
}  // namespace causact::optimal
