// The arm as the optimal-trajectory baselines see it: the world's three arm joints with the
// passive hand held rigid at its rest posture (wrist neutral, digits relaxed), so that the
// forearm and hand move as one body. Its equations of motion,
//   M(q) u̇ + C(q, u) = τ − b u + g(q),
// are those of the world's Simbody arm with the hand's mobilities locked at rest: the same
// mobilizer frames, masses and inertias, read from an ArmHand, the same joint viscosity b and
// gravity. Written with Eigen, templated on the scalar so that automatic differentiation
// gives the collocation's exact derivatives. Frames: W (x forward, y left, z up); q, u as
// ArmAngles (shoulder azimuth, shoulder pitch, elbow); torques on the three arm mobilities
// [N·m] in the sign convention of JointTorques.
#pragma once

#include <array>

#include <Eigen/Dense>

#include "biomech/arm_hand.h"

namespace causact::optimal {

/// The constant data of the rigid arm: mobilizer frames, inertias, viscosity, gravity.
struct RigidArmModel {
  // Shoulder: Simbody Universal (rotation about its F frame's x, then the new y) between W and
  // the upper arm; elbow: Pin (about its F frame's z) between the upper arm and the forearm.
  Eigen::Matrix3d shoulderR_WF;     ///< shoulder F frame in W
  Eigen::Vector3d shoulderP_W;      ///< shoulder centre, W [m]
  Eigen::Matrix3d shoulderR_MB;     ///< upper-arm body frame in the shoulder's M frame
  Eigen::Vector3d shoulderP_MB;     ///< its origin in M [m]
  Eigen::Matrix3d elbowR_BF;        ///< elbow F frame in the upper-arm frame
  Eigen::Vector3d elbowP_BF;        ///< its origin in the upper-arm frame [m]
  Eigen::Matrix3d elbowR_MB;        ///< forearm body frame in the elbow's M frame
  Eigen::Vector3d elbowP_MB;        ///< its origin in M [m]
  /// Upper arm [0] and forearm with the rigid hand [1]: mass [kg], centre of mass in the body
  /// frame [m], inertia about the centre of mass in the body frame [kg·m²].
  std::array<double, 2> mass{};
  std::array<Eigen::Vector3d, 2> com_B;
  std::array<Eigen::Matrix3d, 2> inertia_B;
  /// Centre of the palm's palmar face (ArmHand::palmCentre) in the forearm frame, hand at rest [m].
  Eigen::Vector3d palmCentre_F;
  double jointDamping = 0;   ///< viscosity on each arm joint [N·m·s/rad]
  double gravity = 9.81;     ///< along −W z [m/s²]
  std::array<JointRange, 3> range{};   ///< joint ranges [rad]
  ArmAngles rest{};                    ///< rest posture [rad]

  /// Reads the model of `body` (its ArmParameters, HandParameters) from the Simbody system it
  /// builds, with the hand at rest; `gravity` as in WorldParams.
  static RigidArmModel fromBody(const ArmHand& body, double gravity = 9.81);
};

namespace detail {

template <class S>
Eigen::Matrix<S, 3, 3> rotationX(const S& a) {
  using std::cos, std::sin;
  Eigen::Matrix<S, 3, 3> r;
  r << S(1), S(0), S(0), S(0), cos(a), -sin(a), S(0), sin(a), cos(a);
  return r;
}
template <class S>
Eigen::Matrix<S, 3, 3> rotationY(const S& a) {
  using std::cos, std::sin;
  Eigen::Matrix<S, 3, 3> r;
  r << cos(a), S(0), sin(a), S(0), S(1), S(0), -sin(a), S(0), cos(a);
  return r;
}
template <class S>
Eigen::Matrix<S, 3, 3> rotationZ(const S& a) {
  using std::cos, std::sin;
  Eigen::Matrix<S, 3, 3> r;
  r << cos(a), -sin(a), S(0), sin(a), cos(a), S(0), S(0), S(0), S(1);
  return r;
}

/// Joint axes, axis points and the two bodies' poses at q, in W.
template <class S>
struct ArmPose {
  std::array<Eigen::Matrix<S, 3, 1>, 3> axis;   ///< unit joint axes, W
  std::array<Eigen::Matrix<S, 3, 1>, 3> point;  ///< a point on each axis, W [m]
  std::array<Eigen::Matrix<S, 3, 3>, 2> R;      ///< upper arm, forearm orientation in W
  std::array<Eigen::Matrix<S, 3, 1>, 2> origin; ///< their frame origins, W [m]
};

template <class S>
ArmPose<S> calcPose(const RigidArmModel& m, const Eigen::Matrix<S, 3, 1>& q) {
  using M3 = Eigen::Matrix<S, 3, 3>;
  using V3 = Eigen::Matrix<S, 3, 1>;
  ArmPose<S> p;
  const M3 R_WF = m.shoulderR_WF.cast<S>();
  const M3 R_WX = R_WF * rotationX(q[0]);  // after the azimuth
  const M3 R_WM = R_WX * rotationY(q[1]);
  p.R[0] = R_WM * m.shoulderR_MB.cast<S>();
  p.origin[0] = m.shoulderP_W.cast<S>() + R_WM * m.shoulderP_MB.cast<S>();
  p.axis[0] = R_WF.col(0);
  p.axis[1] = R_WX.col(1);
  p.point[0] = p.point[1] = m.shoulderP_W.cast<S>();
  const M3 R_WF2 = p.R[0] * m.elbowR_BF.cast<S>();
  const V3 elbow = p.origin[0] + p.R[0] * m.elbowP_BF.cast<S>();
  const M3 R_WM2 = R_WF2 * rotationZ(q[2]);
  p.R[1] = R_WM2 * m.elbowR_MB.cast<S>();
  p.origin[1] = elbow + R_WM2 * m.elbowP_MB.cast<S>();
  p.axis[2] = R_WF2.col(2);
  p.point[2] = elbow;
  return p;
}

}  // namespace detail

/// Inverse dynamics by the recursive Newton–Euler algorithm in W: the torques on the three
/// joints that give accelerations `udot` at (q, u), M u̇ + C(q, u) − g(q) with gravity, or
/// M u̇ + C(q, u) without it (viscosity not included) [N·m].
template <class S>
Eigen::Matrix<S, 3, 1> calcInverseDynamics(const RigidArmModel& m, const Eigen::Matrix<S, 3, 1>& q,
                                           const Eigen::Matrix<S, 3, 1>& u,
                                           const Eigen::Matrix<S, 3, 1>& udot, bool withGravity) {
  using V3 = Eigen::Matrix<S, 3, 1>;
  const detail::ArmPose<S> pose = detail::calcPose(m, q);
  // forward: angular velocity and acceleration after each joint, acceleration of each axis
  // point (gravity as an upward acceleration of the base)
  std::array<V3, 3> w, dw, a;
  V3 wPrev = V3::Zero(), dwPrev = V3::Zero();
  V3 aPrev(S(0), S(0), S(withGravity ? m.gravity : 0.0));
  V3 pointPrev = pose.point[0];
  for (int j = 0; j < 3; ++j) {
    const V3 r = pose.point[j] - pointPrev;
    a[j] = aPrev + dwPrev.cross(r) + wPrev.cross(wPrev.cross(r));
    w[j] = wPrev + pose.axis[j] * u[j];
    dw[j] = dwPrev + wPrev.cross(pose.axis[j]) * u[j] + pose.axis[j] * udot[j];
    wPrev = w[j];
    dwPrev = dw[j];
    aPrev = a[j];
    pointPrev = pose.point[j];
  }
  // backward: joint j carries the bodies after it (joint 0: a massless link to joint 1;
  // joint 1: the upper arm; joint 2: the forearm with the hand)
  V3 f = V3::Zero(), n = V3::Zero();  // force, and moment about the next axis point
  V3 tau;
  V3 nextPoint = pose.point[2];
  for (int j = 2; j >= 0; --j) {
    n = n + (nextPoint - pose.point[j]).cross(f);  // moment of the outboard force, moved
    if (j >= 1) {
      const int b = j - 1;  // body index
      const Eigen::Matrix<S, 3, 3> I = pose.R[b] * m.inertia_B[b].cast<S>() * pose.R[b].transpose();
      const V3 c = pose.origin[b] + pose.R[b] * m.com_B[b].cast<S>();
      const V3 r = c - pose.point[j];
      const V3 ac = a[j] + dw[j].cross(r) + w[j].cross(w[j].cross(r));
      const V3 F = ac * S(m.mass[b]);
      const V3 N = I * dw[j] + w[j].cross(I * w[j]);
      f = f + F;
      n = n + N + r.cross(F);
    }
    tau[j] = pose.axis[j].dot(n);
    nextPoint = pose.point[j];
  }
  return tau;
}

/// M(q), the mass matrix of the three joints [kg·m²].
template <class S>
Eigen::Matrix<S, 3, 3> calcMassMatrix(const RigidArmModel& m, const Eigen::Matrix<S, 3, 1>& q) {
  Eigen::Matrix<S, 3, 3> M;
  const Eigen::Matrix<S, 3, 1> zero = Eigen::Matrix<S, 3, 1>::Zero();
  for (int j = 0; j < 3; ++j) {
    Eigen::Matrix<S, 3, 1> e = zero;
    e[j] = S(1);
    M.col(j) = calcInverseDynamics<S>(m, q, zero, e, false);
  }
  return M;
}

/// C(q, u), the Coriolis and centrifugal (velocity-dependent) terms on the left side [N·m].
template <class S>
Eigen::Matrix<S, 3, 1> calcVelocityTerms(const RigidArmModel& m, const Eigen::Matrix<S, 3, 1>& q,
                                         const Eigen::Matrix<S, 3, 1>& u) {
  return calcInverseDynamics<S>(m, q, u, Eigen::Matrix<S, 3, 1>::Zero(), false);
}

/// g(q), the generalized gravity force on the right side [N·m] (−g holds the arm still).
template <class S>
Eigen::Matrix<S, 3, 1> calcGravityForce(const RigidArmModel& m, const Eigen::Matrix<S, 3, 1>& q) {
  const Eigen::Matrix<S, 3, 1> zero = Eigen::Matrix<S, 3, 1>::Zero();
  return -calcInverseDynamics<S>(m, q, zero, zero, true);
}

/// u̇ = M(q)⁻¹ (τ − b u + g(q) − C(q, u)) [rad/s²].
template <class S>
Eigen::Matrix<S, 3, 1> calcForwardDynamics(const RigidArmModel& m, const Eigen::Matrix<S, 3, 1>& q,
                                           const Eigen::Matrix<S, 3, 1>& u,
                                           const Eigen::Matrix<S, 3, 1>& tau) {
  const Eigen::Matrix<S, 3, 1> zero = Eigen::Matrix<S, 3, 1>::Zero();
  const Eigen::Matrix<S, 3, 1> bias = calcInverseDynamics<S>(m, q, u, zero, true);  // C − g
  const Eigen::Matrix<S, 3, 3> M = calcMassMatrix<S>(m, q);
  return M.inverse() * (tau - u * S(m.jointDamping) - bias);
}

/// The palm centre in W at q [m].
template <class S>
Eigen::Matrix<S, 3, 1> calcPalmCentre(const RigidArmModel& m, const Eigen::Matrix<S, 3, 1>& q) {
  const detail::ArmPose<S> pose = detail::calcPose(m, q);
  return pose.origin[1] + pose.R[1] * m.palmCentre_F.cast<S>();
}

/// The palm centre's velocity in W at (q, u) [m/s]: Σ_j u_j a_j × (p − o_j) over the joint
/// axes a_j through the points o_j.
template <class S>
Eigen::Matrix<S, 3, 1> calcPalmVelocity(const RigidArmModel& m, const Eigen::Matrix<S, 3, 1>& q,
                                        const Eigen::Matrix<S, 3, 1>& u) {
  const detail::ArmPose<S> pose = detail::calcPose(m, q);
  const Eigen::Matrix<S, 3, 1> p = pose.origin[1] + pose.R[1] * m.palmCentre_F.cast<S>();
  Eigen::Matrix<S, 3, 1> v = Eigen::Matrix<S, 3, 1>::Zero();
  for (int j = 0; j < 3; ++j) v += pose.axis[j].cross(p - pose.point[j]) * u[j];
  return v;
}

}  // namespace causact::optimal
