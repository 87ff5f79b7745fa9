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
  /// Multiplies kp, ki and kd by `k` (the torque limit stays): stiffer or softer feedback.
  void scaleFeedback(double k) {
    for (int j = 0; j < 3; ++j) {
      kp[j] *= k;
      ki[j] *= k;
      kd[j] *= k;
    }
  }
  /// The integral accumulates only while |s − q| is below this band [rad]
  /// (integral separation: no wind-up during the large-error transport phase,
  /// nor while the hand is blocked far from its goal). kp·band exceeds the
  /// largest gravity torque on each joint (shoulder ~10 N·m, elbow ~2.5 N·m),
  /// so the proportional term alone always brings a sagging joint into it
  /// (choice measured: docs/experiments.md, "PID: integral band").
  double integralBand = 0.60;
  /// Natural frequency ω of the set-point filter [rad/s]; 0: no filter, the PID tracks the
  /// active goal itself. With a filter the PID tracks a set-point s that follows the goal g
  /// through a critically damped second-order system, s̈ = ω²(g − s) − 2ω·ṡ, from the rest
  /// posture at rest: an equilibrium-point trajectory (Flash & Hogan 1985), so the planned
  /// reach out of rest arrives at its goal instead of overshooting it (choice measured:
  /// docs/experiments.md, "PID: set-point filter").
  /// setGoal re-aims the filter from where it is; jumpToGoal moves s to the goal at once.
  /// The trial runner filters only a trial's first goal: each later goal (the return after
  /// a perturbation is removed, Δ2 of a causative pair) is jumped to, so corrections are
  /// the PID's own fast movement (docs/world-revisions.md, "Revision 9: the planned reach
  /// out of rest is smooth").
  /// 95 % of a step is covered in 4.74/ω s.
  double setPointOmega = 8.0;
};

/// PID on the three arm joints toward the active goal, as a Simbody force.
///
/// τ = sat(kp·(s − q) + ki·z − kd·(q̇ − ṡ) + τ_ff), with z the integral of (s − q) and s
/// the set-point: the goal g itself, or g through the set-point filter (PidGains).
/// The integral z is a continuous state (Simbody z, integrated with q and u);
/// anti-windup by conditional integration: ż = 0 on a joint whose error is
/// outside `integralBand`, or whose torque is saturated in the direction the
/// error would push it further. The derivative
/// acts on the measurement relative to the set-point's rate, which is continuous, so a goal
/// switch gives no derivative kick. The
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
  /// Integral of the joint error s − q [rad·s].
  ArmAngles getIntegral(const SimTK::State& state) const;
  void setIntegral(SimTK::State& state, const ArmAngles& z) const;
  /// The set-point s the PID tracks [rad] and its rate ṡ [rad/s]: the goal and 0 without a
  /// filter (PidGains::setPointOmega).
  ArmAngles getSetPoint(const SimTK::State& state) const;
  ArmAngles getSetPointRate(const SimTK::State& state) const;
  /// Starts the filter at rest at `s` (it starts at ArmParameters::rest); no-op without one.
  void setSetPoint(SimTK::State& state, const ArmAngles& s) const;
  /// Sets the active goal and the set-point to it at rest: from here the PID tracks the goal
  /// as an unfiltered one would (ṡ = 0, s = g). Same as setGoal without a filter.
  void jumpToGoal(SimTK::State& state, const ArmAngles& goal) const;
  /// The set-point's acceleration s̈ [rad/s²]: ω²(g − s) − 2ω·ṡ with a filter, 0 without.
  ArmAngles calcSetPointAcceleration(const SimTK::State& state) const;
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
  /// z[zIx_ + 0..2]: integral; with a filter, + 3..5: set-point, + 6..8: its rate.
  mutable SimTK::ZIndex zIx_;
  bool filtered() const { return gains_.setPointOmega > 0; }
};

}  // namespace causact
