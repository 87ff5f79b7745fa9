// The arm's and hand's passive joint forces as one force element: linear springs, linear
// dampers and linear stops, each on one mobility of one mobilized body.
//
// Each term is computed as Simbody's Force::MobilityLinearSpring, MobilityLinearDamper and
// MobilityLinearStop compute it, and the terms are added in the order they were defined.
// Simbody keeps the forces that depend only on positions (the springs) in a cache that it
// adds after the others, so the springs are one element (`positionsOnly`) and the dampers
// and stops another: a mobility's generalized force then has the same bits as with the
// separate elements. Two elements instead of about thirty save the force subsystem's
// per-element overhead (parameter and mobilizer look-ups in the state), about a tenth of a
// trial's time; the mobilities' global q and u indices are looked up once per model.
#pragma once

#include <vector>

#include <Simbody.h>

namespace causact {

class JointPassiveForces : public SimTK::Force::Custom::Implementation {
 public:
  /// `positionsOnly`: springs only, which Simbody then computes once per positions.
  explicit JointPassiveForces(bool positionsOnly) : positionsOnly_(positionsOnly) {}
  /// f = −k (q − q0) on coordinate `whichQ` of `mobod` [N·m/rad, rad].
  void addSpring(const SimTK::MobilizedBody& mobod, SimTK::MobilizerQIndex whichQ,
                 double stiffness, double restAngle);
  /// f = −c u on mobility `whichU` of `mobod` [N·m·s/rad]. Not in a positions-only element.
  void addDamper(const SimTK::MobilizedBody& mobod, SimTK::MobilizerUIndex whichU,
                 double damping);
  /// Outside [low, high]: x = q − high (or q − low), f = min(0, −k x (1 + d q̇)) above and
  /// max(0, −k x (1 − d q̇)) below (Simbody's linear stop; d in s/rad) [N·m/rad, rad].
  /// Not in a positions-only element.
  void addStop(const SimTK::MobilizedBody& mobod, SimTK::MobilizerQIndex whichQ,
               double stiffness, double dissipation, double low, double high);

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces,
                 SimTK::Vector& mobilityForces) const override;
  /// ½ k (q − q0)² for the springs and ½ k x² for the engaged stops [J].
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
  /// Looks up each term's global q and u index (they are fixed from Stage::Model on).
  void realizeModel(SimTK::State& state) const override;
  bool dependsOnlyOnPositions() const override { return positionsOnly_; }

 private:
  enum class Kind { Spring, Damper, Stop };
  struct Term {
    Kind kind;
    SimTK::MobilizedBodyIndex mobod;
    int which;     ///< the mobilizer's q (spring, stop) or u (damper)
    double k;      ///< stiffness, or the damper's damping
    double d;      ///< the stop's dissipation
    double low;    ///< the spring's rest angle, or the stop's lower bound
    double high;   ///< the stop's upper bound
    mutable int q = -1;  ///< global q index (realizeModel)
    mutable int u = -1;  ///< global u index (realizeModel); a stop's u is its q's, as in Simbody
  };
  bool positionsOnly_;
  const SimTK::SimbodyMatterSubsystem* matter_ = nullptr;  ///< of every term's body
  std::vector<Term> terms_;
  void add(const SimTK::MobilizedBody& mobod, Term t);
};

}  // namespace causact
