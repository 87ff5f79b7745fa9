// JointPassiveForces against Simbody's own MobilityLinearSpring, MobilityLinearDamper and
// MobilityLinearStop: the same terms on two identical chains must give the same generalized
// forces to the bit, with stops engaged above and below, and the same potential energy.
#include "biomech/joint_passive_forces.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace causact {
namespace {

using namespace SimTK;

/// A chain of four pins under no gravity, its passive forces built one way or the other.
struct Chain {
  MultibodySystem system;
  SimbodyMatterSubsystem matter{system};
  GeneralForceSubsystem forces{system};
  std::vector<MobilizedBody::Pin> pins;

  explicit Chain(bool combined) {
    Body::Rigid link(MassProperties(0.4, Vec3(0.1, 0, 0), UnitInertia(0.002, 0.02, 0.02)));
    pins.reserve(4);  // `parent` points into it
    MobilizedBody* parent = &matter.updGround();
    for (int i = 0; i < 4; ++i) {
      pins.emplace_back(*parent, Transform(Vec3(i == 0 ? 0.0 : 0.2, 0, 0)), link, Transform());
      parent = &pins.back();
    }
    auto* springs = new JointPassiveForces(true);
    auto* rest = new JointPassiveForces(false);
    for (int i = 0; i < 4; ++i) {
      const double k = 0.5 + i, q0 = 0.1 * i - 0.15, c = 0.02 * (i + 1);
      const double kStop = 40.0 + 10 * i, d = i == 2 ? 0.0 : 0.3, lo = -0.4 + 0.1 * i, hi = 0.5;
      if (combined) {
        springs->addSpring(pins[i], MobilizerQIndex(0), k, q0);
        rest->addDamper(pins[i], MobilizerUIndex(0), c);
        rest->addStop(pins[i], MobilizerQIndex(0), kStop, d, lo, hi);
      } else {
        Force::MobilityLinearSpring(forces, pins[i], MobilizerQIndex(0), k, q0);
        Force::MobilityLinearDamper(forces, pins[i], MobilizerUIndex(0), c);
        Force::MobilityLinearStop(forces, pins[i], MobilizerQIndex(0), kStop, d, lo, hi);
      }
    }
    if (combined) {
      Force::Custom(forces, springs);
      Force::Custom(forces, rest);
    } else {
      delete springs;
      delete rest;
    }
    system.realizeTopology();
  }
};

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(JointPassiveForces, GivesSimbodysSpringDamperAndStopForcesToTheBit) {
  Chain simbody(false), combined(true);
  State a = simbody.system.getDefaultState(), b = combined.system.getDefaultState();
  ASSERT_EQ(a.getNQ(), 4);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-0.9, 0.9), rate(-4.0, 4.0);
  int above = 0, below = 0;
  for (int n = 0; n < 200; ++n) {
    for (int i = 0; i < 4; ++i) {
      a.updQ()[i] = b.updQ()[i] = angle(rng);
      a.updU()[i] = b.updU()[i] = rate(rng);
      above += a.getQ()[i] > 0.5;
      below += a.getQ()[i] < -0.4 + 0.1 * i;
    }
    simbody.system.realize(a, Stage::Dynamics);
    combined.system.realize(b, Stage::Dynamics);
    const Vector& fa = simbody.system.getMobilityForces(a, Stage::Dynamics);
    const Vector& fb = combined.system.getMobilityForces(b, Stage::Dynamics);
    for (int i = 0; i < 4; ++i)
      EXPECT_TRUE(sameBits(fa[i], fb[i])) << "state " << n << " mobility " << i << ": " << fa[i]
                                          << " against " << fb[i];
    EXPECT_NEAR(simbody.system.calcPotentialEnergy(a), combined.system.calcPotentialEnergy(b),
                1e-12);
    // a velocity-only change: Simbody reuses the springs' cached forces
    for (int i = 0; i < 4; ++i) a.updU()[i] = b.updU()[i] = rate(rng);
    simbody.system.realize(a, Stage::Dynamics);
    combined.system.realize(b, Stage::Dynamics);
    for (int i = 0; i < 4; ++i)
      EXPECT_TRUE(sameBits(simbody.system.getMobilityForces(a, Stage::Dynamics)[i],
                           combined.system.getMobilityForces(b, Stage::Dynamics)[i]))
          << "state " << n << " mobility " << i << " after a velocity change";
  }
  EXPECT_GT(above, 50);  // both stops were exercised
  EXPECT_GT(below, 50);
}

TEST(JointPassiveForces, RefusesVelocityTermsInAPositionsOnlyElementAndBadParameters) {
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  MobilizedBody::Pin pin(matter.Ground(), Transform(),
                         Body::Rigid(MassProperties(1, Vec3(0), UnitInertia(1))), Transform());
  JointPassiveForces springs(true), rest(false);
  EXPECT_NO_THROW(springs.addSpring(pin, MobilizerQIndex(0), 1.0, 0.0));
  EXPECT_THROW(springs.addDamper(pin, MobilizerUIndex(0), 1.0), std::logic_error);
  EXPECT_THROW(springs.addStop(pin, MobilizerQIndex(0), 1.0, 0.0, -1, 1), std::logic_error);
  EXPECT_TRUE(springs.dependsOnlyOnPositions());
  EXPECT_FALSE(rest.dependsOnlyOnPositions());
  EXPECT_THROW(rest.addDamper(pin, MobilizerUIndex(0), -1.0), std::invalid_argument);
  EXPECT_THROW(rest.addStop(pin, MobilizerQIndex(0), 1.0, 0.0, 1, -1), std::invalid_argument);
  EXPECT_THROW(rest.addStop(pin, MobilizerQIndex(0), -1.0, 0.0, -1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace causact
