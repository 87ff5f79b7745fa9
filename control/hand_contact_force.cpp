#include "control/hand_contact_force.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "objects/primitive_contact.h"
#include "objects/smooth_step.h"

namespace causact {

using namespace SimTK;

namespace {

/// Friction coefficient at slip speed v (in multiples of the transition
/// velocity): rises smoothly from 0 to us by v = 1, falls to ud by v = 3
/// (Stribeck), plus the viscous part uv·v. Simbody's CompliantContactSubsystem law.
double stribeckFriction(double us, double ud, double uv, double v) {
  double dry;
  if (v >= 3) dry = ud;
  else if (v >= 1) dry = us - (us - ud) * smoothStep5((v - 1) / 2);
  else dry = us * smoothStep5(v);
  return dry + uv * v;
}

/// Combined coefficient of two surfaces' friction coefficients: 2ab/(a+b).
double combinedFriction(double a, double b) {
  const double p = 2 * a * b;
  return p != 0 ? p / (a + b) : 0.0;
}

/// Velocity in G of the material point of body frame B (pose X_GB, spatial
/// velocity V_GB) at p_G.
Vec3 pointVelocity(const Transform& X_GB, const SpatialVec& V_GB, const Vec3& p_G) {
  return V_GB[1] + V_GB[0] % (p_G - X_GB.p());
}

}  // namespace

HandContactForce::HandContactForce(const SimbodyMatterSubsystem& matter, const ArmHand& body,
                                   double transitionVelocity)
    : matter_(matter), transitionVelocity_(transitionVelocity), spheres_(body.surfaces()) {
  if (!(transitionVelocity > 0))
    throw std::invalid_argument("HandContactForce: transition velocity must be > 0");

  const std::vector<MobilizedBodyIndex> own = body.bodies();
  for (MobilizedBodyIndex b(0); b < matter.getNumBodies(); ++b) {
    if (std::find(own.begin(), own.end(), b) != own.end()) continue;
    const Body& rigid = matter.getMobilizedBody(b).getBody();
    for (int i = 0; i < rigid.getNumContactSurfaces(); ++i) {
      const ContactSurface& surface = rigid.getContactSurface(i);
      const ContactGeometry& geo = surface.getShape();
      WorldSurface w{b, rigid.getContactSurfaceTransform(i), Shape::HalfSpace, Vec3(0), 0.0,
                     surface.getMaterial()};
      if (ContactGeometry::HalfSpace::isInstance(geo)) {
        w.shape = Shape::HalfSpace;
      } else if (ContactGeometry::Brick::isInstance(geo)) {
        w.shape = Shape::Brick;
        w.halfLengths = ContactGeometry::Brick::getAs(geo).getHalfLengths();
      } else if (ContactGeometry::Cylinder::isInstance(geo)) {
        w.shape = Shape::CappedCylinder;
        w.radius = ContactGeometry::Cylinder::getAs(geo).getRadius();
      } else {
        throw std::invalid_argument(
            "HandContactForce: body " + std::to_string(int(b)) +
            " has a contact surface it cannot meet (half-spaces, bricks and capped cylinders only; "
            "mesh objects need SphereContactTracking::Simbody)");
      }
      surfaces_.push_back(w);
    }
  }
  // each body's spheres: bounded about their centres' mean
  for (const BodySurface& sphere : spheres_) {
    auto it = std::find_if(bounds_.begin(), bounds_.end(),
                           [&](const BodyBound& b) { return b.body == sphere.body; });
    if (it == bounds_.end()) it = bounds_.insert(bounds_.end(), BodyBound{sphere.body, Vec3(0), 0});
    boundOf_.push_back(static_cast<int>(it - bounds_.begin()));
  }
  std::vector<int> count(bounds_.size(), 0);
  for (std::size_t i = 0; i < spheres_.size(); ++i) {
    bounds_[boundOf_[i]].centre_B += spheres_[i].centre_B;
    ++count[boundOf_[i]];
  }
  for (std::size_t b = 0; b < bounds_.size(); ++b) bounds_[b].centre_B /= count[b];
  for (std::size_t i = 0; i < spheres_.size(); ++i) {
    BodyBound& b = bounds_[boundOf_[i]];
    b.radius = std::max(b.radius, (spheres_[i].centre_B - b.centre_B).norm() + spheres_[i].radius);
  }
}

bool HandContactForce::mayReach(const WorldSurface& surface, const Vec3& c_S, double r,
                                double margin) {
  const double reach = r + margin;
  switch (surface.shape) {
    case Shape::HalfSpace:  // occupies x > 0 of S
      return -c_S[0] < reach;
    case Shape::Brick: {
      const Vec3& h = surface.halfLengths;
      return std::abs(c_S[0]) < h[0] + reach && std::abs(c_S[1]) < h[1] + reach &&
             std::abs(c_S[2]) < h[2] + reach;
    }
    case Shape::CappedCylinder:
      return c_S[2] < reach && std::hypot(c_S[0], c_S[1]) < surface.radius + reach;
  }
  return true;
}

void HandContactForce::findTouches(const State& state, std::vector<Touch>& touches) const {
  touches.clear();
  // body poses, each looked up once
  std::vector<Transform> X_GB(matter_.getNumBodies());
  std::vector<char> known(X_GB.size(), 0);
  const auto pose = [&](MobilizedBodyIndex b) -> const Transform& {
    if (!known[b]) {
      X_GB[b] = matter_.getMobilizedBody(b).getBodyTransform(state);
      known[b] = 1;
    }
    return X_GB[b];
  };
  std::vector<Transform> X_GS(surfaces_.size());
  for (std::size_t j = 0; j < surfaces_.size(); ++j)
    X_GS[j] = pose(surfaces_[j].body) * surfaces_[j].X_BS;
  // which bodies' spheres may reach which surface; 1 µm of margin covers the rounding by
  // far, so every pair skipped here is one its own test below rejects
  const std::size_t J = surfaces_.size();
  std::vector<char> near(bounds_.size() * J);
  for (std::size_t b = 0; b < bounds_.size(); ++b) {
    const Vec3 c_G = pose(bounds_[b].body) * bounds_[b].centre_B;
    for (std::size_t j = 0; j < J; ++j)
      near[b * J + j] = mayReach(surfaces_[j], ~X_GS[j] * c_G, bounds_[b].radius, 1e-6);
  }

  for (std::size_t i = 0; i < spheres_.size(); ++i) {
    const BodySurface& sphere = spheres_[i];
    const double r = sphere.radius;
    const char* nearSurface = &near[boundOf_[i] * J];
    if (std::none_of(nearSurface, nearSurface + J, [](char n) { return n != 0; })) continue;
    const Vec3 c_G = pose(sphere.body) * sphere.centre_B;
    for (std::size_t j = 0; j < J; ++j) {
      if (!nearSurface[j]) continue;
      const WorldSurface& surface = surfaces_[j];
      const Vec3 c_S = ~X_GS[j] * c_G;
      // Exact rejection first, then the contact geometry in S
      // (objects/primitive_contact.h for bricks and capped cylinders).
      PrimitiveContactGeometry g;
      double R = r;  // Hertz effective radius [m]
      switch (surface.shape) {
        case Shape::HalfSpace: {
          // occupies x > 0 of S; outward normal −x
          const double height = -c_S[0];
          if (height >= r) continue;
          g.normal = UnitVec3(-XAxis);
          g.point = Vec3(0, c_S[1], c_S[2]);
          g.depth = r - height;
          break;
        }
        case Shape::Brick: {
          const Vec3& h = surface.halfLengths;
          if (std::abs(c_S[0]) >= h[0] + r || std::abs(c_S[1]) >= h[1] + r ||
              std::abs(c_S[2]) >= h[2] + r)
            continue;
          g = calcSphereBrickContact(h, c_S, r);
          R = calcEffectiveRadius(g, r);
          break;
        }
        case Shape::CappedCylinder: {
          if (c_S[2] >= r || std::hypot(c_S[0], c_S[1]) >= surface.radius + r) continue;
          g = calcSphereCylinderContact(surface.radius, c_S, r);
          R = calcEffectiveRadius(g, r);
          break;
        }
      }
      if (g.depth <= 0) continue;

      // Hertz circular contact, surface 1 = the world's surface, surface 2 =
      // the sphere; material combination as in Simbody's CompliantContactSubsystem.
      const ContactMaterial& m1 = surface.material;
      const ContactMaterial& m2 = sphere.material;
      const double k1 = m1.getStiffness23(), k2 = m2.getStiffness23();
      const double s1 = k2 / (k1 + k2), s2 = 1 - s1;  // share of the deformation
      const double x = g.depth;
      const double k = k1 * s1;                         // combined E^(2/3)
      const double dissipation = m1.getDissipation() * s1 + m2.getDissipation() * s2;
      const double fH = (4.0 / 3.0) * k * x * std::sqrt(R * k * x);

      const UnitVec3 n_G = X_GS[j].R() * g.normal;  // out of the surface, toward the sphere
      // patch origin halfway between the undeformed surfaces, moved toward the stiffer one
      const Vec3 origin_G = X_GS[j] * (g.point - 0.5 * x * Vec3(g.normal));
      const Vec3 p_G = origin_G + (x * (0.5 - s1)) * Vec3(n_G);

      const MobilizedBody& sphereBody = matter_.getMobilizedBody(sphere.body);
      const MobilizedBody& surfaceBody = matter_.getMobilizedBody(surface.body);
      const Vec3 vel = pointVelocity(pose(sphere.body), sphereBody.getBodyVelocity(state), p_G) -
                       pointVelocity(pose(surface.body), surfaceBody.getBodyVelocity(state), p_G);
      const double xdot = -dot(vel, n_G);  // penetration rate
      const double fHC = fH * 1.5 * dissipation * xdot;
      const double fNormal = fH + fHC;
      if (fNormal <= 0) continue;  // pulling apart faster than the surfaces recover: no force

      Vec3 friction(0);
      const Vec3 slip = vel + xdot * Vec3(n_G);  // tangential relative velocity
      const double slipSq = slip.normSqr();
      if (slipSq > square(SignificantReal)) {
        const double vslip = std::sqrt(slipSq);
        const double us = combinedFriction(m1.getStaticFriction(), m2.getStaticFriction());
        const double ud = combinedFriction(m1.getDynamicFriction(), m2.getDynamicFriction());
        const double uv = combinedFriction(m1.getViscousFriction(), m2.getViscousFriction());
        const double mu =
            stribeckFriction(us, ud, uv * transitionVelocity_, vslip / transitionVelocity_);
        friction = (-fNormal * mu / vslip) * slip;
      }
      touches.push_back({static_cast<int>(i), static_cast<int>(j), c_G, p_G,
                         fNormal * Vec3(n_G) + friction, 0.4 * fH * x});
    }
  }
}

std::vector<SphereContact> HandContactForce::contacts(const State& state) const {
  std::vector<Touch> touches;
  findTouches(state, touches);
  std::vector<SphereContact> out;
  out.reserve(touches.size());
  for (const Touch& t : touches)
    out.push_back({t.sphere, surfaces_[t.surface].body, t.centre_G, t.point_G, t.force_G});
  return out;
}

void HandContactForce::calcForce(const State& state, Vector_<SpatialVec>& bodyForces,
                                 Vector_<Vec3>&, Vector&) const {
  std::vector<Touch> touches;
  findTouches(state, touches);
  for (const Touch& t : touches) {
    const MobilizedBodyIndex a = spheres_[t.sphere].body, b = surfaces_[t.surface].body;
    const Vec3 oa = matter_.getMobilizedBody(a).getBodyOriginLocation(state);
    const Vec3 ob = matter_.getMobilizedBody(b).getBodyOriginLocation(state);
    bodyForces[a] += SpatialVec((t.point_G - oa) % t.force_G, t.force_G);
    bodyForces[b] -= SpatialVec((t.point_G - ob) % t.force_G, t.force_G);
  }
}

Real HandContactForce::calcPotentialEnergy(const State& state) const {
  std::vector<Touch> touches;
  findTouches(state, touches);
  Real energy = 0;
  for (const Touch& t : touches) energy += t.potentialEnergy;
  return energy;
}

}  // namespace causact
