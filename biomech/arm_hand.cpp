#include "biomech/arm_hand.h"

#include "biomech/joint_passive_forces.h"

#include <cmath>
#include <stdexcept>

namespace causact {

using namespace SimTK;

namespace {

const Vec3 kSkin(0.93, 0.76, 0.64);
const Vec3 kPadSkin(0.90, 0.62, 0.58);
const Vec3 kSleeve(0.30, 0.45, 0.70);

Vec3 toVec3(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

/// Mass properties of a solid rod along body x from 0 to length, about the body origin.
MassProperties rodMass(double mass, double length, double radius, double comDistance,
                       double transverseGyration) {
  const Vec3 com(comDistance, 0, 0);
  const double kt2 = transverseGyration * transverseGyration;
  const UnitInertia central(0.5 * radius * radius, kt2, kt2);
  return MassProperties(mass, com, central.shiftFromCentroid(-com));
}

/// Uniform solid cylinder along x from 0 to length.
MassProperties uniformRod(double mass, double length, double radius) {
  const double kt2 = (3.0 * radius * radius + length * length) / 12.0;
  return rodMass(mass, length, radius, 0.5 * length, std::sqrt(kt2));
}

/// Rotation taking DecorativeCylinder's y axis onto body x.
const Rotation kYtoX(-Pi / 2, ZAxis);

void decorateCapsule(Body& body, double length, double radius, const Vec3& colour) {
  body.addDecoration(Transform(kYtoX, Vec3(0.5 * length, 0, 0)),
                     DecorativeCylinder(radius, 0.5 * length).setColor(colour).setResolution(3));
  body.addDecoration(Transform(Vec3(0)), DecorativeSphere(radius).setColor(colour));
  body.addDecoration(Transform(Vec3(length, 0, 0)), DecorativeSphere(radius).setColor(colour));
}

}  // namespace

ArmHand::ArmHand(ArmParameters arm, HandParameters hand)
    : arm_(std::move(arm)), hand_(std::move(hand)), layout_(makeTaxelLayout(hand_)) {
  if (hand_.digits.size() < 3 || hand_.digits.front().flexionSign >= 0)
    throw std::invalid_argument("hand: need a thumb (flexionSign < 0) first and >= 2 fingers");
}

void ArmHand::addTo(SimbodyMatterSubsystem& matter, GeneralForceSubsystem& forces,
                    ContactCliqueId clique, const BodyOptions& options,
                    SphereContactTracking tracking) {
  const SegmentParameters& ua = arm_.upperArm;
  const SegmentParameters& fa = arm_.forearm;

  // Universal rotates about F x, then about the new y. F x = W z gives the
  // azimuth; the new y is horizontal, and a positive pitch lowers the arm.
  const Rotation R_xToZ(-Pi / 2, YAxis);
  // Pin rotates about F z; F z = −(body y) makes a positive elbow angle raise
  // the forearm.
  const Rotation R_zToMinusY(Pi / 2, XAxis);

  Body::Rigid upperBody(rodMass(ua.mass, ua.length, ua.radius, ua.comDistance(),
                                ua.gyrationFraction * ua.length));
  decorateCapsule(upperBody, ua.length, ua.radius, kSleeve);
  upperArm_ = MobilizedBody::Universal(matter.Ground(), Transform(R_xToZ, toVec3(arm_.shoulder_W)),
                                       upperBody, Transform(R_xToZ, Vec3(0)));

  Body::Rigid foreBody(rodMass(fa.mass, fa.length, fa.radius, fa.comDistance(),
                               fa.gyrationFraction * fa.length));
  decorateCapsule(foreBody, fa.length, fa.radius, kSkin);
  forearm_ = MobilizedBody::Pin(upperArm_, Transform(R_zToMinusY, Vec3(ua.length, 0, 0)), foreBody,
                                Transform(R_zToMinusY, Vec3(0)));

  // Palm: a box from the wrist to the knuckles, palmar face at +y.
  const double L = hand_.palmLength, W = hand_.palmWidth, T = hand_.palmThickness;
  const Vec3 palmCom(0.5 * L, 0, 0);
  const UnitInertia palmCentral = UnitInertia::brick(0.5 * L, 0.5 * T, 0.5 * W);
  Body::Rigid palmBody(MassProperties(hand_.palmMass, palmCom,
                                      palmCentral.shiftFromCentroid(-palmCom)));
  palmBody.addDecoration(Transform(palmCom),
                         DecorativeBrick(Vec3(0.5 * L, 0.5 * T, 0.5 * W)).setColor(kSkin));
  // Wrist universal: first flexion about H z (toward the palm), then deviation.
  palm_ = MobilizedBody::Universal(forearm_, Transform(R_xToZ, Vec3(fa.length, 0, 0)), palmBody,
                                   Transform(R_xToZ, Vec3(0)));

  proximal_.clear();
  distal_.clear();
  for (const DigitParameters& g : hand_.digits) {
    // Digit frame D: x along the straight digit, z the flexion axis, y = z × x.
    const UnitVec3 x(std::cos(g.heading), std::sin(g.heading), 0);
    const UnitVec3 z(0, 0, g.flexionSign);
    const Rotation R_HD(x, XAxis, Vec3(z), ZAxis);
    Body::Rigid proxBody(uniformRod(g.proximalMass, g.proximalLength, g.radius));
    decorateCapsule(proxBody, g.proximalLength, g.radius, kSkin);
    proximal_.emplace_back(palm_, Transform(R_HD, Vec3(g.baseX, g.baseY, g.baseZ)), proxBody,
                           Transform());
    Body::Rigid distBody(uniformRod(g.distalMass, g.distalLength, 0.9 * g.radius));
    decorateCapsule(distBody, g.distalLength, 0.9 * g.radius, kSkin);
    distal_.emplace_back(proximal_.back(), Transform(Vec3(g.proximalLength, 0, 0)), distBody,
                         Transform());
  }

  // --- passive and limiting forces (two elements; terms in this order) --------
  auto* springs = new JointPassiveForces(true);
  auto* passive = new JointPassiveForces(false);  // dampers and stops
  const double stopDiss = options.damping ? arm_.stopDissipation : 0.0;
  if (options.stops) {
    const MobilizedBody* armJoint[3] = {&upperArm_, &upperArm_, &forearm_};
    const int armQ[3] = {0, 1, 0};
    for (int j = 0; j < 3; ++j)
      passive->addStop(*armJoint[j], MobilizerQIndex(armQ[j]), arm_.stopStiffness, stopDiss,
                       arm_.range[j].low, arm_.range[j].high);
  }
  if (options.damping) {
    passive->addDamper(upperArm_, MobilizerUIndex(0), arm_.jointDamping);
    passive->addDamper(upperArm_, MobilizerUIndex(1), arm_.jointDamping);
    passive->addDamper(forearm_, MobilizerUIndex(0), arm_.jointDamping);
  }
  const double wristRange[2] = {hand_.wristFlexRange, hand_.wristDeviationRange};
  for (int k = 0; k < 2; ++k) {
    springs->addSpring(palm_, MobilizerQIndex(k), hand_.wristStiffness, 0.0);
    if (options.damping) passive->addDamper(palm_, MobilizerUIndex(k), hand_.wristDamping);
    if (options.stops)
      passive->addStop(palm_, MobilizerQIndex(k), arm_.stopStiffness * 0.1, stopDiss,
                       -wristRange[k], wristRange[k]);
  }
  for (std::size_t d = 0; d < hand_.digits.size(); ++d) {
    const DigitParameters& g = hand_.digits[d];
    const MobilizedBody* joint[2] = {&proximal_[d], &distal_[d]};
    const double k[2] = {g.baseStiffness, g.distalStiffness};
    const double rest[2] = {g.restBase, g.restDistal};
    for (int j = 0; j < 2; ++j) {
      springs->addSpring(*joint[j], MobilizerQIndex(0), k[j], rest[j]);
      if (options.damping) passive->addDamper(*joint[j], MobilizerUIndex(0), hand_.digitDamping);
      if (options.stops)
        passive->addStop(*joint[j], MobilizerQIndex(0), hand_.digitStopStiffness, stopDiss,
                         hand_.digitStopLow, hand_.digitStopHigh);
    }
  }
  Force::Custom(forces, springs);  // the force subsystem owns them
  Force::Custom(forces, passive);

  // --- taxels and sleeve contact surfaces ------------------------------------
  surfaces_.clear();
  const auto addSphere = [&](MobilizedBody& mobod, const Vec3& centre, double radius,
                             const ContactMaterial& material, int taxel) {
    int ordinal = -1;
    if (tracking == SphereContactTracking::Simbody)
      ordinal = mobod.updBody().addContactSurface(
          Transform(centre),
          ContactSurface(ContactGeometry::Sphere(radius), material).joinClique(clique));
    surfaces_.push_back({mobod.getMobilizedBodyIndex(), ordinal, taxel, centre, radius, material});
  };
  for (std::size_t i = 0; i < layout_.taxels.size(); ++i) {
    const TaxelSpec& t = layout_.taxels[i];
    const SkinClass skin = layout_.regions[t.region].skin;
    const bool soft = skin == SkinClass::Pad || skin == SkinClass::Phalanx;
    MobilizedBody& mobod = const_cast<MobilizedBody&>(partBody(t.part, t.digit));
    Body& body = mobod.updBody();
    body.addDecoration(Transform(toVec3(t.centre)),
                       DecorativeSphere(t.radius).setColor(soft ? kPadSkin : kSkin));
    if (!options.contact) continue;
    const ContactMaterial material(soft ? hand_.padSkinStiffness : hand_.palmSkinStiffness,
                                   hand_.skinDissipation, hand_.skinStaticFriction,
                                   hand_.skinDynamicFriction);
    addSphere(mobod, toVec3(t.centre), t.radius, material, static_cast<int>(i));
  }
  if (options.contact) {
    // Non-sensing sleeve spheres so the forearm and upper arm cannot pass
    // through objects.
    const ContactMaterial sleeve(hand_.palmSkinStiffness, hand_.skinDissipation,
                                 hand_.skinStaticFriction, hand_.skinDynamicFriction);
    const std::pair<MobilizedBody*, const SegmentParameters*> limbs[2] = {{&upperArm_, &ua},
                                                                          {&forearm_, &fa}};
    for (const auto& [mobod, seg] : limbs)
      for (double f : {0.35, 0.65, 0.92}) {
        // the limb tapers toward its distal joint (the wrist is narrow)
        const double radius = seg->radius * (f > 0.9 ? 0.7 : 1.0);
        addSphere(*mobod, Vec3(f * seg->length, 0, 0), radius, sleeve, -1);
      }
  }
}

const MobilizedBody& ArmHand::partBody(HandPart part, int digit) const {
  switch (part) {
    case HandPart::Palm: return palm_;
    case HandPart::Proximal: return proximal_.at(digit);
    case HandPart::Distal: return distal_.at(digit);
  }
  return palm_;
}

void ArmHand::setRestState(State& state) const {
  setArmAngles(state, arm_.rest);
  palm_.setQToFitRotation(state, Rotation());
  for (std::size_t d = 0; d < hand_.digits.size(); ++d) {
    proximal_[d].setOneQ(state, 0, hand_.digits[d].restBase);
    distal_[d].setOneQ(state, 0, hand_.digits[d].restDistal);
    proximal_[d].setOneU(state, 0, 0.0);
    distal_[d].setOneU(state, 0, 0.0);
  }
  palm_.setUToFitAngularVelocity(state, Vec3(0));
  upperArm_.setUToFitAngularVelocity(state, Vec3(0));
  forearm_.setOneU(state, 0, 0.0);
}

ArmAngles ArmHand::armAngles(const State& state) const {
  return {upperArm_.getOneQ(state, 0), upperArm_.getOneQ(state, 1), forearm_.getOneQ(state, 0)};
}

ArmAngles ArmHand::armRates(const State& state) const {
  return {upperArm_.getOneU(state, 0), upperArm_.getOneU(state, 1), forearm_.getOneU(state, 0)};
}

void ArmHand::setArmAngles(State& state, const ArmAngles& q) const {
  upperArm_.setOneQ(state, 0, q[0]);
  upperArm_.setOneQ(state, 1, q[1]);
  forearm_.setOneQ(state, 0, q[2]);
}

std::vector<double> ArmHand::handAngles(const State& state) const {
  std::vector<double> a{palm_.getOneQ(state, 0), palm_.getOneQ(state, 1)};
  for (std::size_t d = 0; d < proximal_.size(); ++d) {
    a.push_back(proximal_[d].getOneQ(state, 0));
    a.push_back(distal_[d].getOneQ(state, 0));
  }
  return a;
}

void ArmHand::setHandAngles(State& state, const std::vector<double>& a) const {
  if (static_cast<int>(a.size()) != passiveDofs())
    throw std::invalid_argument("hand angles: expected " + std::to_string(passiveDofs()) +
                                ", got " + std::to_string(a.size()));
  palm_.setOneQ(state, 0, a[0]);
  palm_.setOneQ(state, 1, a[1]);
  for (std::size_t d = 0; d < proximal_.size(); ++d) {
    proximal_[d].setOneQ(state, 0, a[2 + 2 * d]);
    distal_[d].setOneQ(state, 0, a[3 + 2 * d]);
  }
}

std::array<UIndex, 3> ArmHand::armUIndices(const State& state) const {
  const UIndex u0 = upperArm_.getFirstUIndex(state);
  return {u0, UIndex(u0 + 1), forearm_.getFirstUIndex(state)};
}

Vec3 ArmHand::palmCentre(const State& state) const {
  return palm_.findStationLocationInGround(
      state, Vec3(0.5 * hand_.palmLength, 0.5 * hand_.palmThickness, 0));
}

Vec3 ArmHand::wristCentre(const State& state) const {
  return palm_.getBodyOriginLocation(state);
}

std::vector<MobilizedBodyIndex> ArmHand::bodies() const {
  std::vector<MobilizedBodyIndex> out{upperArm_.getMobilizedBodyIndex(),
                                      forearm_.getMobilizedBodyIndex(),
                                      palm_.getMobilizedBodyIndex()};
  for (std::size_t d = 0; d < proximal_.size(); ++d) {
    out.push_back(proximal_[d].getMobilizedBodyIndex());
    out.push_back(distal_[d].getMobilizedBodyIndex());
  }
  return out;
}

}  // namespace causact
