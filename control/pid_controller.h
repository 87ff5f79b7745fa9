// Joint-space PID feedback toward a single goal motor state (paper §2.2–2.3.1).
#pragma once

#include <array>
#include <functional>

#include <Simbody.h>

#include "biomech/arm_hand.h"

namespace causact {

/// Gains and limits of the arm's PID loop, per joint (azimuth, pitch, elbow).
///
/// Chosen so a reach across the workspace takes about half a second: with the
/// arm's inertia about the shoulder (~0.15–0.25 kg·m²) the proportional and
/// derivative gains give ω ≈ 13–16 rad/s, ζ ≈ 0.7–0.9; the integral gain
/// removes the gravity offset (up to ~10 N·m) within ~0.5 s. The torque
/// limits are about twice the largest gravity torque.
struct PidGains {
  std::array<double, 3> kp{40.0, 40.0, 20.0};         ///< [N·m/rad]
  std::array<double, 3> ki{100.0, 100.0, 50.0};       ///< [N·m/(rad·s)]
  std::array<double, 3> kd{8.0, 8.0, 3.0};            ///< [N·m·s/rad]
  std::array<double, 3> torqueLimit{25.0, 25.0, 12.0};///< |τ| ≤ limit [N·m]
  /// The integral accumulates only while |g − q| is below this band [rad]
  /// (integral separation: no wind-up during the large-error transport phase,
  /// nor while the hand is blocked far from its goal). kp·band exceeds the
  /// largest gravity torque on each joint (shoulder ~10 N·m, elbow ~2.5 N·m),
  /// so the proportional term alone always brings a sagging joint into it.
  /// 0.60 rather than 0.30: with 0.30 the integral started only in the last part
  /// of the approach, the arm arrived sagging under gravity (pitch and elbow
  /// 0.04–0.08 rad off, the hand on the table) and rose to its goal over the next
  /// second, so a plain reach to a touch posture pressed in past it and grasped at
  /// 5 of 46 locations (plain reaches should almost never grasp, slap or punch);
  /// with 0.60 none of the 46 does.
  double integralBand = 0.60;
};

/// PID on the three arm joints toward the active goal, as a Simbody force.
///
/// τ = sat(kp·(g − q) + ki·z − kd·q̇ + τ_ff), with z the integral of (g − q).
/// The integral z is a continuous state (Simbody z, integrated with q and u);
/// anti-windup by conditional integration: ż = 0 on a joint whose error is
/// outside `integralBand`, or whose torque is saturated in the direction the
/// error would push it further. The derivative
/// acts on the measurement, so a goal switch gives no derivative kick. The
/// active goal is a discrete state variable that the perturbation schedule
/// switches during a trial.
class PidController : public SimTK::Force::Custom::Implementation {
 public:
  /// Optional feed-forward torque added before saturation [N·m] (e.g. gravity
  /// or Coriolis compensation in studies).
  using Feedforward = std::function<ArmAngles(const SimTK::State&)>;

  PidController(const SimTK::SimbodyMatterSubsystem& matter, const ArmHand& body,
                PidGains gains = {}, Feedforward feedforward = {});

  const PidGains& gains() const { return gains_; }

  /// Sets the active goal; invalidates Stage::Dynamics.
  void setGoal(SimTK::State& state, const ArmAngles& goal) const;
  ArmAngles getGoal(const SimTK::State& state) const;
  /// Integral of the joint error [rad·s].
  ArmAngles getIntegral(const SimTK::State& state) const;
  void setIntegral(SimTK::State& state, const ArmAngles& z) const;
  /// Torque the controller applies at `state` (after saturation) [N·m]. Stage::Velocity.
  ArmAngles calcTorque(const SimTK::State& state) const;

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces,
                 SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void realizeTopology(SimTK::State& state) const override;
  void realizeAcceleration(const SimTK::State& state) const override;

 private:
  /// Unsaturated command and its saturated value.
  void command(const SimTK::State& state, ArmAngles& raw, ArmAngles& applied) const;

  const SimTK::SimbodyMatterSubsystem& matter_;
  const ArmHand& body_;
  PidGains gains_;
  Feedforward feedforward_;
  mutable SimTK::DiscreteVariableIndex goalIx_;
  mutable SimTK::ZIndex zIx_;
};

}  // namespace causact
