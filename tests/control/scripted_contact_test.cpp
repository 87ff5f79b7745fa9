// Scripted contacts on the real body and cylinder give the expected tactile class
// (the paper's hand-defined patterns: grasp, slap, punch, touch).
#include <gtest/gtest.h>

#include "biomech/arm_kinematics.h"
#include "biomech/tactile_classifier.h"
#include "control/scripted_arm_drive.h"
#include "control/world.h"
#include "objects/object_catalog.h"

namespace causact {
namespace {

using namespace SimTK;

constexpr double kCylX = 0.40, kCylY = 0.0;  // cylinder placement [m]
constexpr double kHeight = 0.085;            // palm-centre height for the scripts [m]

/// Arm angles that put the palm centre at the cylinder's axis plus an offset
/// `along` the arm direction and `normal` along the palm normal [m].
ArmAngles palmNearCylinder(const ArmHand& body, double along, double normal, double z = kHeight) {
  const double az = std::atan2(kCylY, kCylX);
  const double ux = std::cos(az), uy = std::sin(az), nx = -uy, ny = ux;
  const auto q = solvePalmCentre(body.arm(), body.hand(),
                                 {kCylX + along * ux + normal * nx, kCylY + along * uy + normal * ny, z});
  if (!q) throw std::runtime_error("script posture out of reach");
  return *q;
}

struct ScriptResult {
  TactileOutcome outcome;
  double tableForcePeak = 0.0;
};

/// Runs the world with the arm driven along `path`; classifies contacts with
/// the cylinder sampled every 2 ms. `setup` may change the initial state.
ScriptResult runScript(const std::vector<ArmWaypoint>& path, double duration,
                       const std::function<void(const World&, State&)>& setup = {}) {
  WorldParameters params;
  World world(params, makeObject("cylinder"), {kCylX, kCylY},
              [&](MultibodySystem&, GeneralForceSubsystem& forces, const ArmHand& body) {
                Force::Custom(forces, new ScriptedArmDrive(body, path));
              });
  State s = world.restState();
  if (setup) setup(world, s);
  world.system().realize(s, Stage::Velocity);
  CPodesIntegrator integ(world.system(), CPodes::BDF, CPodes::Newton);
  integ.setAccuracy(1e-4);
  TimeStepper ts(world.system(), integ);
  ts.initialize(s);
  const auto target = world.object()->bodies();
  std::vector<TactileFrame> frames;
  const int n = static_cast<int>(std::lround(duration / 0.002));
  for (int k = 1; k <= n; ++k) {
    ts.stepTo(0.002 * k);
    const State& sk = integ.getState();
    world.system().realize(sk, Stage::Velocity);
    frames.push_back(world.taxels().read(sk, &target));
  }
  return {classifyTactile(world.body().taxels().regions, frames), 0.0};
}

/// Rest → above the start posture → start posture → strike posture (→ back).
std::vector<ArmWaypoint> approach(const ArmHand& body, double along, double n0, double n1,
                                  double strikeTime, bool retreat) {
  const ArmAngles start = palmNearCylinder(body, along, n0);
  const ArmAngles high = palmNearCylinder(body, along, n0, 0.25);
  const ArmAngles hit = palmNearCylinder(body, along, n1);
  std::vector<ArmWaypoint> path{{0.0, body.arm().rest}, {0.3, high}, {0.6, start}, {0.7, start},
                                {0.7 + strikeTime, hit}};
  if (retreat) path.push_back({0.75 + 2 * strikeTime, start});
  return path;
}

TEST(ScriptedContact, OppositionSqueezeOfThumbAndFingersIsAGrasp) {
  const ArmHand body;
  // The cylinder inside the hand's C; digits start opened and their springs
  // close them onto it. Checked at several nearby placements of the hand.
  for (double along : {-0.046, -0.042})
    for (double normal : {-0.046, -0.042}) {
      const ArmAngles hold = palmNearCylinder(body, along, normal);
      const auto r = runScript({{0.0, hold}, {0.01, hold}}, 1.0, [&](const World& w, State& s) {
        w.body().setArmAngles(s, hold);
        for (std::size_t d = 0; d < w.body().hand().digits.size(); ++d) {
          w.body().proximal(d).setOneQ(s, 0, d == 0 ? -0.1 : 0.2);
          w.body().distal(d).setOneQ(s, 0, d == 0 ? 0.0 : 0.2);
        }
      });
      EXPECT_EQ(r.outcome.winner, TactileClass::Grasp) << along << " " << normal;
      EXPECT_GT(r.outcome.score, 0.0);
    }
}

TEST(ScriptedContact, QuickPalmStrikeIsASlap) {
  const ArmHand body;
  // the heel of the palm, between the wrist and the thumb, strikes and withdraws
  const auto r = runScript(approach(body, 0.0175, -0.15, -0.03, 0.06, true), 1.2);
  EXPECT_EQ(r.outcome.winner, TactileClass::Slap);
  EXPECT_EQ(r.outcome.richScores[0], 0.0);  // not held: no grasp
}

TEST(ScriptedContact, ForcefulKnuckleStrikeIsAPunch) {
  const ArmHand body;
  // backhand: the knuckles lead into the cylinder
  const auto r = runScript(approach(body, -0.0475, 0.15, 0.058, 0.06, true), 1.2);
  EXPECT_EQ(r.outcome.winner, TactileClass::Punch);
}

TEST(ScriptedContact, LightFingertipContactIsTouchOnly) {
  const ArmHand body;
  // slow approach until the fingertips just reach the cylinder
  const auto r = runScript(approach(body, -0.064, -0.15, -0.080, 0.5, false), 1.6);
  EXPECT_EQ(r.outcome.winner, TactileClass::Touch);
  EXPECT_GT(r.outcome.touchScore, 0.5);  // fingerpads rank high
  for (double s : r.outcome.richScores) EXPECT_EQ(s, 0.0);
}

TEST(ScriptedContact, PlainReachWithoutContactIsNothing) {
  const ArmHand body;
  const auto r = runScript(approach(body, -0.064, -0.15, -0.15, 0.5, false), 1.4);
  EXPECT_EQ(r.outcome.winner, TactileClass::None);
  EXPECT_LT(r.outcome.firstContactTime, 0.0);
}

}  // namespace
}  // namespace causact
