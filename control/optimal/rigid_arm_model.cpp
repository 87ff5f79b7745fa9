#include "control/optimal/rigid_arm_model.h"

#include <Simbody.h>

namespace causact::optimal {

using namespace SimTK;

namespace {

// ::Eigen, not SimTK::Eigen (simmath's eigen-solver class), which `using namespace SimTK`
// would make ambiguous

::Eigen::Matrix3d toEigen(const Rotation& r) {
  ::Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r[i][j];
  return m;
}
::Eigen::Vector3d toEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace

RigidArmModel RigidArmModel::fromBody(const ArmHand& body, double gravity) {
  ArmHand copy(body.arm(), body.hand());
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  BodyOptions options;
  options.contact = false;
  options.stops = false;
  copy.addTo(matter, forces, ContactSurface::createNewContactClique(), options);
  system.realizeTopology();
  State state = system.getDefaultState();
  copy.setRestState(state);
  system.realize(state, Stage::Position);

  RigidArmModel m;
  const Transform shoulderF = copy.upperArm().getDefaultInboardFrame();
  const Transform shoulderMB = ~copy.upperArm().getDefaultOutboardFrame();
  const Transform elbowF = copy.forearm().getDefaultInboardFrame();
  const Transform elbowMB = ~copy.forearm().getDefaultOutboardFrame();
  m.shoulderR_WF = toEigen(shoulderF.R());
  m.shoulderP_W = toEigen(shoulderF.p());
  m.shoulderR_MB = toEigen(shoulderMB.R());
  m.shoulderP_MB = toEigen(shoulderMB.p());
  m.elbowR_BF = toEigen(elbowF.R());
  m.elbowP_BF = toEigen(elbowF.p());
  m.elbowR_MB = toEigen(elbowMB.R());
  m.elbowP_MB = toEigen(elbowMB.p());

  // upper arm as it is; the forearm with every hand body, in the forearm frame
  const MassProperties upper = copy.upperArm().getBodyMassProperties(state);
  const Transform X_WF = copy.forearm().getBodyTransform(state);
  double mass = 0;
  Vec3 moment(0);       // Σ m c, forearm frame [kg·m]
  Inertia aboutOrigin(0);  // about the forearm origin, forearm frame
  for (MobilizedBodyIndex b : copy.bodies()) {
    if (b == copy.upperArm().getMobilizedBodyIndex()) continue;
    const MobilizedBody& mob = matter.getMobilizedBody(b);
    const MassProperties mp = mob.getBodyMassProperties(state);
    const Transform X_FB = ~X_WF * mob.getBodyTransform(state);
    const MassProperties inF = mp.calcTransformedMassProps(~X_FB);  // takes the new frame in B
    mass += inF.getMass();
    moment += inF.getMass() * inF.getMassCenter();
    aboutOrigin += inF.getInertia();
  }
  const Vec3 com = moment / mass;
  const Inertia central = aboutOrigin.shiftToMassCenter(com, mass);
  m.mass = {upper.getMass(), mass};
  m.com_B = {toEigen(upper.getMassCenter()), toEigen(com)};
  const Inertia upperCentral = upper.calcCentralInertia();
  for (int k = 0; k < 2; ++k) {
    const Mat33 I = (k == 0 ? upperCentral : central).toMat33();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m.inertia_B[k](i, j) = I[i][j];
  }
  m.palmCentre_F = toEigen(~X_WF * copy.palmCentre(state));
  m.jointDamping = body.arm().jointDamping;
  m.gravity = gravity;
  m.range = body.arm().range;
  m.rest = body.arm().rest;
  return m;
}

}  // namespace causact::optimal
