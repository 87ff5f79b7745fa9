#include "biomech/joint_passive_forces.h"

#include <algorithm>
#include <stdexcept>

namespace causact {

using namespace SimTK;

void JointPassiveForces::addSpring(const MobilizedBody& mobod, MobilizerQIndex whichQ,
                                   double stiffness, double restAngle) {
  add(mobod, {Kind::Spring, {}, int(whichQ), stiffness, 0.0, restAngle, 0.0});
}

void JointPassiveForces::addDamper(const MobilizedBody& mobod, MobilizerUIndex whichU,
                                   double damping) {
  if (positionsOnly_) throw std::logic_error("JointPassiveForces: a damper depends on velocities");
  if (!(damping >= 0)) throw std::invalid_argument("JointPassiveForces: damping must be >= 0");
  add(mobod, {Kind::Damper, {}, int(whichU), damping, 0.0, 0.0, 0.0});
}

void JointPassiveForces::addStop(const MobilizedBody& mobod, MobilizerQIndex whichQ,
                                 double stiffness, double dissipation, double low, double high) {
  if (positionsOnly_) throw std::logic_error("JointPassiveForces: a stop depends on velocities");
  if (!(stiffness >= 0 && dissipation >= 0))
    throw std::invalid_argument("JointPassiveForces: a stop's stiffness and dissipation must be >= 0");
  if (!(low <= high)) throw std::invalid_argument("JointPassiveForces: a stop's low bound is above its high");
  add(mobod, {Kind::Stop, {}, int(whichQ), stiffness, dissipation, low, high});
}

void JointPassiveForces::add(const MobilizedBody& mobod, Term t) {
  if (matter_ && matter_ != &mobod.getMatterSubsystem())
    throw std::invalid_argument("JointPassiveForces: every body must be in one matter subsystem");
  matter_ = &mobod.getMatterSubsystem();
  t.mobod = mobod.getMobilizedBodyIndex();
  terms_.push_back(t);
}

void JointPassiveForces::realizeModel(State& state) const {
  for (const Term& t : terms_) {
    const MobilizedBody& mobod = matter_->getMobilizedBody(t.mobod);
    if (t.kind != Kind::Damper) t.q = int(mobod.getFirstQIndex(state)) + t.which;
    t.u = int(mobod.getFirstUIndex(state)) + t.which;
  }
}

void JointPassiveForces::calcForce(const State& state, Vector_<SpatialVec>&, Vector_<Vec3>&,
                                   Vector& mobilityForces) const {
  const Vector& q = state.getQ();
  const Vector& u = state.getU();
  const Vector* qdot = nullptr;  // looked up once, and only if an engaged stop dissipates
  for (const Term& t : terms_) {
    switch (t.kind) {
      case Kind::Spring:
        mobilityForces[t.u] += -t.k * (q[t.q] - t.low);
        break;
      case Kind::Damper:
        mobilityForces[t.u] += -t.k * u[t.u];
        break;
      case Kind::Stop: {
        if (t.k == 0) break;
        const Real qt = q[t.q];
        if (!(qt > t.high || qt < t.low)) break;
        if (t.d != 0 && !qdot) qdot = &state.getQDot();
        const Real rate = t.d != 0 ? (*qdot)[t.q] : Real(0);
        if (qt > t.high) {
          const Real x = qt - t.high;
          const Real fraw = t.k * x * (1 + t.d * rate);
          mobilityForces[t.u] += std::min(Real(0), -fraw);
        } else {
          const Real x = qt - t.low;
          const Real fraw = t.k * x * (1 - t.d * rate);
          mobilityForces[t.u] += std::max(Real(0), -fraw);
        }
        break;
      }
    }
  }
}

Real JointPassiveForces::calcPotentialEnergy(const State& state) const {
  const Vector& q = state.getQ();
  Real e = 0;
  for (const Term& t : terms_) {
    if (t.kind == Kind::Spring) {
      const Real x = q[t.q] - t.low;
      e += t.k * x * x / 2;
    } else if (t.kind == Kind::Stop) {
      const Real qt = q[t.q];
      const Real x = qt > t.high ? qt - t.high : qt < t.low ? qt - t.low : 0.0;
      e += t.k * x * x / 2;
    }
  }
  return e;
}

}  // namespace causact
