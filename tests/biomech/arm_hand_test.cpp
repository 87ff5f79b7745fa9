// The body: kinematic conventions, anthropometry, passive energy conservation.
#include "biomech/arm_hand.h"
#include "biomech/arm_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "control/world.h"

namespace causact {
namespace {

using namespace SimTK;

WorldParameters passiveOnly() {
  WorldParameters p;
  p.body.damping = false;
  p.body.contact = false;
  p.body.stops = false;
  return p;
}

TEST(ArmHand, HandAnglesSetAndReadBackInTheRecordedOrder) {
  World world(passiveOnly(), nullptr, {});
  const ArmHand& body = world.body();
  State s = world.restState();
  ASSERT_EQ(static_cast<int>(body.handAngles(s).size()), body.passiveDofs());
  std::vector<double> a;
  for (int k = 0; k < body.passiveDofs(); ++k) a.push_back(0.01 * (k + 1));
  body.setHandAngles(s, a);
  EXPECT_EQ(body.handAngles(s), a);
  // the order: wrist flexion and deviation, then base and distal per digit
  EXPECT_EQ(body.palm().getOneQ(s, 0), a[0]);
  EXPECT_EQ(body.palm().getOneQ(s, 1), a[1]);
  const int last = static_cast<int>(body.hand().digits.size()) - 1;
  EXPECT_EQ(body.proximal(0).getOneQ(s, 0), a[2]);
  EXPECT_EQ(body.distal(last).getOneQ(s, 0), a.back());
  a.pop_back();
  EXPECT_THROW(body.setHandAngles(s, a), std::invalid_argument);
}

TEST(ArmHand, StraightArmPointsForwardAndAnglesMoveItAsDocumented) {
  World world(passiveOnly(), nullptr, {});
  const ArmHand& body = world.body();
  const ArmParameters& a = body.arm();
  State s = world.restState();
  const Vec3 shoulder(a.shoulder_W[0], a.shoulder_W[1], a.shoulder_W[2]);
  const double reach = a.upperArm.length + a.forearm.length;

  body.setArmAngles(s, {0, 0, 0});
  world.system().realize(s, Stage::Position);
  EXPECT_NEAR((body.wristCentre(s) - (shoulder + Vec3(reach, 0, 0))).norm(), 0.0, 1e-12);

  body.setArmAngles(s, {0.3, 0, 0});  // azimuth left
  world.system().realize(s, Stage::Position);
  EXPECT_NEAR(body.wristCentre(s)[1], reach * std::sin(0.3), 1e-12);

  body.setArmAngles(s, {0, 0.4, 0});  // pitch down
  world.system().realize(s, Stage::Position);
  EXPECT_NEAR(body.wristCentre(s)[2], shoulder[2] - reach * std::sin(0.4), 1e-12);

  body.setArmAngles(s, {0, 0, 0.5});  // elbow flexion raises the forearm
  world.system().realize(s, Stage::Position);
  EXPECT_NEAR(body.wristCentre(s)[2], shoulder[2] + a.forearm.length * std::sin(0.5), 1e-12);
  const ArmAngles q = body.armAngles(s);
  EXPECT_EQ(q[2], 0.5);
}

TEST(ArmHand, MassesFollowWinterTable41) {
  World world(passiveOnly(), nullptr, {});
  const ArmHand& body = world.body();
  const State s = world.restState();
  // Winter (2009) Table 4.1 fractions of a 70 kg body.
  EXPECT_NEAR(body.upperArm().getBodyMass(s), 0.028 * 70, 1e-12);
  EXPECT_NEAR(body.forearm().getBodyMass(s), 0.016 * 70, 1e-12);
  double hand = body.palm().getBodyMass(s);
  for (std::size_t d = 0; d < body.hand().digits.size(); ++d)
    hand += body.proximal(d).getBodyMass(s) + body.distal(d).getBodyMass(s);
  EXPECT_NEAR(hand, 0.006 * 70, 1e-12);
  EXPECT_EQ(world.matter().getNumMobilities(), ArmHand::kActuatedDofs + body.passiveDofs());
}

TEST(ArmHand, EveryFingerpadHasAtLeastFourTaxels) {
  const ArmHand body;
  const TaxelLayout& layout = body.taxels();
  for (const auto& g : body.hand().digits) {
    const int region = layout.regionIndex(g.name + "_pad");
    ASSERT_GE(region, 0) << g.name;
    int n = 0;
    for (const auto& t : layout.taxels) n += t.region == region;
    EXPECT_GE(n, 4) << g.name;
  }
  for (const char* name : {"palm", "back", "knuckles"}) EXPECT_GE(layout.regionIndex(name), 0);
  // palm and back are less sensitive than the pads
  EXPECT_GT(body.hand().palmThreshold, body.hand().padThreshold);
  EXPECT_GT(body.hand().backThreshold, body.hand().padThreshold);
}

/// Which of a phalanx's contact spheres a large sphere (radius R, centre on the phalanx's
/// x–y plane at x) meets first when it approaches along the phalanx y axis from the back
/// (side = −1) or from the pad side (+1): the one it touches at the largest distance.
const TaxelSpec* firstMet(const TaxelLayout& layout, HandPart part, int digit, double x,
                          double side, double R) {
  const TaxelSpec* first = nullptr;
  double bestY = -1e9;
  for (const TaxelSpec& t : layout.taxels) {
    if (t.part != part || t.digit != digit) continue;
    const double reach2 = (R + t.radius) * (R + t.radius) - (x - t.centre[0]) * (x - t.centre[0]) -
                          t.centre[2] * t.centre[2];
    if (reach2 <= 0) continue;
    const double y = side * t.centre[1] + std::sqrt(reach2);  // probe centre distance at touch
    if (y > bestY) bestY = y, first = &t;
  }
  return first;
}

// An object pressed against a digit from behind must meet the back of the digit, not pass
// through the phalanx into its pads; from the pad side it must still meet the pads.
TEST(ArmHand, DigitsAreSolidFromBehindAndPadsLeadOnThePadSide) {
  const ArmHand body;
  const TaxelLayout& layout = body.taxels();
  const double R = 0.03;  // the cylinder's radius [m]
  for (int d = 0; d < static_cast<int>(body.hand().digits.size()); ++d) {
    const DigitParameters& g = body.hand().digits[d];
    for (const auto& [part, length] : {std::pair{HandPart::Proximal, g.proximalLength},
                                       std::pair{HandPart::Distal, g.distalLength}}) {
      for (double f = 0.1; f <= 0.9 + 1e-9; f += 0.05) {
        const TaxelSpec* back = firstMet(layout, part, d, f * length, -1.0, R);
        ASSERT_NE(back, nullptr) << g.name << " " << f;
        const SkinClass skin = layout.regions[back->region].skin;
        EXPECT_TRUE(skin != SkinClass::Pad && skin != SkinClass::Phalanx)
            << g.name << (part == HandPart::Proximal ? " proximal" : " distal") << " at " << f
            << " of its length: met from behind by " << layout.regions[back->region].name;
      }
      for (double f = 0.35; f <= 0.65 + 1e-9; f += 0.05) {
        const TaxelSpec* pad = firstMet(layout, part, d, f * length, +1.0, R);
        ASSERT_NE(pad, nullptr);
        const SkinClass skin = layout.regions[pad->region].skin;
        EXPECT_TRUE(skin == SkinClass::Pad || skin == SkinClass::Phalanx)
            << g.name << " at " << f << ": met on the pad side by "
            << layout.regions[pad->region].name;
      }
    }
  }
}

TEST(ArmHand, RestPostureIsClearOfTheTable) {
  World world(WorldParameters{}, nullptr, {});
  const State s = world.restState();
  const TaxelLayout& layout = world.body().taxels();
  for (const BodySurface& surf : world.body().surfaces()) {
    const Vec3 p = world.matter().getMobilizedBody(surf.body).getBodyOriginLocation(s);
    EXPECT_GT(p[2], 0.1);
  }
  const TactileFrame f = world.taxels().read(s);
  for (double v : f.taxelForce) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(f.taxelForce.size(), layout.taxels.size());
}

/// With damping, control and contact off, the arm, the wrist and digit springs
/// and gravity form a conservative system: total energy must be constant.
TEST(ArmHand, PassiveEnergyIsConserved) {
  World world(passiveOnly(), nullptr, {});
  MultibodySystem& system = world.updSystem();
  State s = world.restState();
  // start away from equilibrium and moving
  world.body().setArmAngles(s, {0.2, 0.3, 1.0});
  for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = 0.5 * std::sin(1.0 + i);
  system.realize(s, Stage::Dynamics);
  const double e0 = system.calcEnergy(s);

  RungeKuttaMersonIntegrator integ(system);
  integ.setAccuracy(1e-11);
  TimeStepper ts(system, integ);
  ts.initialize(s);
  double maxKinetic = 0.0, maxDrift = 0.0;
  for (int k = 1; k <= 100; ++k) {
    ts.stepTo(0.01 * k);
    const State& sk = integ.getState();
    system.realize(sk, Stage::Dynamics);
    maxKinetic = std::max(maxKinetic, system.calcKineticEnergy(sk));
    maxDrift = std::max(maxDrift, std::abs(system.calcEnergy(sk) - e0));
  }
  ASSERT_GT(maxKinetic, 0.1);  // the motion is real
  EXPECT_LT(maxDrift / maxKinetic, 1e-6) << "drift " << maxDrift << " J, KE " << maxKinetic;
}

}  // namespace
}  // namespace causact

namespace causact {
namespace {

TEST(ArmKinematics, ClosedFormMatchesSimbodyAndInvertsIt) {
  WorldParameters p;
  p.body.contact = false;
  World world(p, nullptr, {});
  const ArmHand& body = world.body();
  SimTK::State s = world.restState();
  for (const ArmAngles& q : {ArmAngles{0.0, 0.9, 1.2}, ArmAngles{-0.5, 1.2, 0.8},
                             ArmAngles{0.7, 0.6, 1.9}, ArmAngles{0.2, 1.4, 0.3}}) {
    body.setArmAngles(s, q);
    world.system().realize(s, SimTK::Stage::Position);
    const SimTK::Vec3 simbody = body.palmCentre(s);
    const auto closed = palmCentreAt(body.arm(), body.hand(), q);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(closed[i], simbody[i], 1e-12);
    const auto back = solvePalmCentre(body.arm(), body.hand(), closed);
    ASSERT_TRUE(back.has_value());
    for (int i = 0; i < 3; ++i) EXPECT_NEAR((*back)[i], q[i], 1e-9);
  }
  EXPECT_FALSE(solvePalmCentre(body.arm(), body.hand(), {2.0, 0.0, 0.0}).has_value());
}

}  // namespace
}  // namespace causact
