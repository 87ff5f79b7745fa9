// A tiny Simbody world holding one object, for the objects tests: matter,
// forces, gravity (−9.81 along W z), contact tracker and compliant contact.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <Simbody.h>

#include "objects/action_recognition.h"
#include "objects/primitive_contact.h"
#include "objects/scene_object.h"

namespace causact::test {

/// Contact material of the test worlds: stiff rubber-like (E = 1e6 Pa), some dissipation.
inline SimTK::ContactMaterial testMaterial() {
  return SimTK::ContactMaterial(/*stiffness [Pa]*/ 1.0e6, /*dissipation [s/m]*/ 1.0,
                                /*mu_s*/ 0.8, /*mu_d*/ 0.6, /*mu_v*/ 0.0);
}

/// Applies a force fixed in Ground to a body station, switched on and off with
/// raised-cosine ramps: 0 before t0, full from t0+ramp to t1−ramp, 0 after t1.
class PulseForce : public SimTK::Force::Custom::Implementation {
 public:
  PulseForce(const SimTK::MobilizedBody& body, const SimTK::Vec3& p_BS,
             const SimTK::Vec3& F_G, double t0, double t1, double ramp)
      : body_(body), p_BS_(p_BS), F_G_(F_G), t0_(t0), t1_(t1), ramp_(ramp) {}

  /// Envelope in [0, 1] at time t.
  double calcEnvelope(double t) const {
    if (t <= t0_ || t >= t1_) return 0.0;
    const double up = std::min(1.0, (t - t0_) / ramp_);
    const double down = std::min(1.0, (t1_ - t) / ramp_);
    const double s = std::min(up, down);
    return 0.5 - 0.5 * std::cos(SimTK::Pi * s);
  }
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    const double e = calcEnvelope(state.getTime());
    if (e > 0) body_.applyForceToBodyPoint(state, p_BS_, e * F_G_, bodyForces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  SimTK::MobilizedBody body_;
  SimTK::Vec3 p_BS_, F_G_;
  double t0_, t1_, ramp_;
};

/// One object (optionally) on a table, in a world with gravity and contact.
struct ObjectTestWorld {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::ContactTrackerSubsystem tracker{system};
  SimTK::CompliantContactSubsystem contact{system, tracker};
  SimTK::ContactCliqueId worldClique = SimTK::ContactSurface::createNewContactClique();
  static constexpr double kGravity = 9.81;  ///< [m/s²]

  /// Adds gravity (if `withGravity`) and `object` at `at`, its surfaces in
  /// contact model `model` (the Hertz primitives' trackers are registered).
  explicit ObjectTestWorld(SceneObject* object, TablePlacement at = {0.35, 0.1},
                           bool withGravity = true,
                           ObjectContactModel model = ObjectContactModel::Hertz)
      : object_(object) {
    addPrimitiveContactTrackers(tracker);
    if (withGravity) SimTK::Force::Gravity(forces, matter, SimTK::Vec3(0, 0, -kGravity));
    if (object_) object_->addTo(matter, forces, at, ObjectContext{worldClique, testMaterial(), model});
  }

  /// realizeTopology, default state, object at rest, realized to Position.
  SimTK::State makeRestState() {
    SimTK::State state = system.realizeTopology();
    if (object_) object_->resetState(state);
    system.realizeModel(state);
    system.realize(state, SimTK::Stage::Position);
    return state;
  }

  /// Integrates from `state` to tEnd with RK Merson (accuracy `accuracy`),
  /// sampling the object's displacement every dt; returns the samples.
  std::vector<DisplacementSample> simulate(SimTK::State& state, double tEnd, double dt,
                                           double accuracy = 1e-6) {
    SimTK::RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper stepper(system, integ);
    stepper.initialize(state);
    std::vector<DisplacementSample> samples;
    auto record = [&](const SimTK::State& s) {
      samples.push_back({s.getTime(), object_->displacement(s)});
    };
    record(integ.getState());
    const int n = static_cast<int>(std::ceil(tEnd / dt - 1e-9));
    for (int k = 1; k <= n; ++k) {
      stepper.stepTo(std::min(tEnd, k * dt));
      record(integ.getState());
    }
    state = integ.getState();
    return samples;
  }

 private:
  SceneObject* object_;
};

}  // namespace causact::test
