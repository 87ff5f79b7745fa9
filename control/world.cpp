#include "control/world.h"

#include "biomech/simbody_body_contacts.h"
#include "control/hand_contact_force.h"
#include "objects/primitive_contact.h"

namespace causact {

using namespace SimTK;

namespace {

/// Decorations on Ground that make pictures readable: the table top, and the
/// torso and head the arm belongs to. They have no mass and no contact.
void decorateGround(SimbodyMatterSubsystem& matter, const ArmParameters& arm) {
  Body& ground = matter.Ground().updBody();
  const Vec3 woodTop(0.76, 0.60, 0.42);
  ground.addDecoration(Transform(Vec3(0.35, 0.0, -0.02)),
                       DecorativeBrick(Vec3(0.55, 0.60, 0.02)).setColor(woodTop));
  const Vec3 shoulder(arm.shoulder_W[0], arm.shoulder_W[1], arm.shoulder_W[2]);
  const Vec3 shirt(0.30, 0.45, 0.70);
  ground.addDecoration(Transform(shoulder + Vec3(-0.10, 0.16, -0.12)),
                       DecorativeBrick(Vec3(0.08, 0.17, 0.20)).setColor(shirt));
  ground.addDecoration(Transform(shoulder + Vec3(-0.08, 0.16, 0.20)),
                       DecorativeSphere(0.085).setColor(Vec3(0.93, 0.76, 0.64)));
}

}  // namespace

World::World(const WorldParameters& params, std::unique_ptr<SceneObject> object,
             const TablePlacement& at, const ForceInstaller& addForces)
    : params_(params),
      matter_(system_),
      forces_(system_),
      tracker_(system_),
      contact_(system_, tracker_),
      body_(params.arm, params.hand),
      object_(std::move(object)),
      at_(at) {
  if (params_.gravity)
    gravity_ = Force::Gravity(forces_, matter_, -ZAxis, params_.gravityAcceleration);
  contact_.setTransitionVelocity(params_.frictionTransitionVelocity);
  addPrimitiveContactTrackers(tracker_);

  const ContactCliqueId worldClique = ContactSurface::createNewContactClique();
  const ContactCliqueId bodyClique = ContactSurface::createNewContactClique();

  // Table top: a half-space whose outward normal is +W z. HalfSpace occupies
  // x > 0 of its own frame, outward normal −x; rotate −x onto +z.
  const ContactMaterial table(params_.tableStiffness, params_.surfaceDissipation,
                              params_.surfaceStaticFriction, params_.surfaceDynamicFriction);
  matter_.Ground().updBody().addContactSurface(
      Transform(Rotation(Pi / 2, YAxis), Vec3(0)),
      ContactSurface(ContactGeometry::HalfSpace(), table).joinClique(worldClique));
  decorateGround(matter_, params_.arm);

  const bool mesh = params_.objectContact == ObjectContactModel::ElasticFoundation;
  const SphereContactTracking tracking =
      mesh ? SphereContactTracking::Simbody : params_.handContact;
  body_.addTo(matter_, forces_, bodyClique, params_.body, tracking);
  if (object_) {
    ObjectContext ctx;
    ctx.worldClique = worldClique;
    ctx.contactModel = params_.objectContact;
    ctx.material = ContactMaterial(mesh ? params_.meshFoundationStiffness : params_.objectStiffness,
                                   params_.surfaceDissipation, params_.surfaceStaticFriction,
                                   params_.surfaceDynamicFriction);
    object_->addTo(matter_, forces_, at_, ctx);
  }
  // The world's surfaces stay Simbody contact surfaces (all in one clique, so
  // the tracker pairs none of them); HandContactForce reads them from the bodies.
  if (tracking == SphereContactTracking::HandContactForce) {
    auto* hand = new HandContactForce(matter_, body_, params_.frictionTransitionVelocity);
    Force::Custom(forces_, hand);  // the force subsystem owns it
    bodyContacts_ = hand;
  }
  if (addForces) addForces(system_, forces_, body_);
  system_.realizeTopology();
  if (!bodyContacts_) {
    simbodyContacts_ = std::make_unique<SimbodyBodyContacts>(body_, tracker_, contact_);
    bodyContacts_ = simbodyContacts_.get();
  }
  taxels_ = std::make_unique<TaxelSensor>(body_, *bodyContacts_);
}

State World::restState() const {
  State state = system_.getDefaultState();
  body_.setRestState(state);
  if (object_) object_->resetState(state);
  state.setTime(0.0);
  system_.realize(state, Stage::Velocity);
  return state;
}

}  // namespace causact
