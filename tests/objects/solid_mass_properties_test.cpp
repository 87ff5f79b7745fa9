// Solid mass properties against textbook formulas (parallel-axis theorem).
#include <gtest/gtest.h>

#include "objects/solid_mass_properties.h"

namespace causact {
namespace {

TEST(SolidMassPropertiesTest, BoxAboutOffsetOrigin) {
  const double rho = 700, a = 0.01, b = 0.02, c = 0.08;  // half dims [m]
  const SimTK::Vec3 com(0.01, -0.02, 0.08);
  const SimTK::MassProperties mp = calcBoxMassProperties(rho, SimTK::Vec3(a, b, c), com);
  const double m = rho * 8 * a * b * c;
  EXPECT_NEAR(mp.getMass(), m, 1e-15);
  const SimTK::Inertia I = mp.calcInertia();  // about the origin
  // I_xx = m/3·(b²+c²) + m·(y²+z²); I_xy = −m·x·y
  EXPECT_NEAR(I.getMoments()[0], m * (b * b + c * c) / 3 + m * (com[1] * com[1] + com[2] * com[2]), 1e-15);
  EXPECT_NEAR(I.getMoments()[2], m * (a * a + b * b) / 3 + m * (com[0] * com[0] + com[1] * com[1]), 1e-15);
  EXPECT_NEAR(I.getProducts()[0], -m * com[0] * com[1], 1e-15);
  EXPECT_EQ(mp.getMassCenter(), com);
}

TEST(SolidMassPropertiesTest, CylinderAboutOffsetOrigin) {
  const double rho = 700, r = 0.03, h = 0.07;
  const SimTK::Vec3 com(0, 0, h);
  const SimTK::MassProperties mp = calcCylinderMassProperties(rho, r, h, com);
  const double m = rho * M_PI * r * r * 2 * h;
  EXPECT_NEAR(mp.getMass(), m, 1e-14);
  const SimTK::Inertia I = mp.calcInertia();
  EXPECT_NEAR(I.getMoments()[2], m * r * r / 2, 1e-15);
  EXPECT_NEAR(I.getMoments()[0], m * (3 * r * r + 4 * h * h) / 12 + m * h * h, 1e-15);
}

TEST(SolidMassPropertiesTest, RejectsNonPositiveSizes) {
  EXPECT_THROW(calcBoxMassProperties(700, SimTK::Vec3(0, 1, 1), SimTK::Vec3(0)),
               std::invalid_argument);
  EXPECT_THROW(calcCylinderMassProperties(-1, 0.1, 0.1, SimTK::Vec3(0)), std::invalid_argument);
}

}  // namespace
}  // namespace causact
