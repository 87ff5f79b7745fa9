#include "objects/one_coordinate_object.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace causact {

OneCoordinateObject::OneCoordinateObject(std::string typeName, EventSense sense)
    : typeName_(std::move(typeName)), sense_(sense) {}

void OneCoordinateObject::requireNotAdded() const {
  if (moving_.isInSubsystem()) throw std::logic_error(typeName_ + "::addTo called twice");
}

void OneCoordinateObject::requireAdded() const {
  if (!moving_.isInSubsystem()) throw std::logic_error(typeName_ + ": not added to a system");
}

SimTK::MobilizedBody::Weld OneCoordinateObject::weldToTable(
    SimTK::SimbodyMatterSubsystem& matter, const TablePlacement& at, const SimTK::Body& body) {
  using namespace SimTK;
  return MobilizedBody::Weld(matter.updGround(), Transform(Vec3(at.x, at.y, 0)), body,
                             Transform());
}

void OneCoordinateObject::attach(SimTK::GeneralForceSubsystem& forces,
                                 const SimTK::MobilizedBody& base,
                                 const SimTK::MobilizedBody& moving,
                                 const CoordinateSpring& spring, const SimTK::Vec3& p_AR) {
  using namespace SimTK;
  requireNotAdded();
  base_ = base;
  moving_ = moving;
  p_AR_ = p_AR;
  Force::MobilityLinearSpring(forces, moving_, MobilizerQIndex(0), spring.stiffness,
                              spring.naturalQ);
  Force::MobilityLinearDamper(forces, moving_, MobilizerUIndex(0), spring.damping);
  Force::MobilityLinearStop(forces, moving_, MobilizerQIndex(0), spring.stopStiffness,
                            spring.stopDissipation, spring.lowerStop, spring.upperStop);
}

void OneCoordinateObject::resetState(SimTK::State& state) const { setCoordinate(state, 0.0); }

double OneCoordinateObject::coordinate(const SimTK::State& state) const {
  requireAdded();
  return moving_.getOneQ(state, 0);
}

void OneCoordinateObject::setCoordinate(SimTK::State& state, double q) const {
  requireAdded();
  moving_.setOneQ(state, 0, q);
  moving_.setOneU(state, 0, 0.0);
}

double OneCoordinateObject::calcEventSign(double q) const {
  switch (sense_) {
    case EventSense::Increasing:
      return 1.0;
    case EventSense::Decreasing:
      return -1.0;
    case EventSense::EitherWay:
      return q >= 0 ? 1.0 : -1.0;
  }
  throw std::logic_error(typeName_ + ": unknown event sense");
}

double OneCoordinateObject::displacement(const SimTK::State& state) const {
  const double q = coordinate(state);
  return sense_ == EventSense::EitherWay ? std::abs(q) : calcEventSign(q) * q;
}

double OneCoordinateObject::displacementRate(const SimTK::State& state) const {
  const double q = coordinate(state);
  return calcEventSign(q) * moving_.getOneU(state, 0);
}

std::vector<SimTK::MobilizedBodyIndex> OneCoordinateObject::bodies() const {
  if (!moving_.isInSubsystem()) return {};
  return {base_.getMobilizedBodyIndex(), moving_.getMobilizedBodyIndex()};
}

SimTK::Vec3 OneCoordinateObject::referencePoint(const SimTK::State& state) const {
  requireAdded();
  return base_.getBodyTransform(state) * p_AR_;
}

SimTK::MobilizedBodyIndex OneCoordinateObject::movingBody() const {
  if (!moving_.isInSubsystem()) return {};
  return moving_.getMobilizedBodyIndex();
}

ObjectDescription OneCoordinateObject::describe() const {
  return {name(), affordedEvent(), describeParameters()};
}

}  // namespace causact
