#include "studies/model_description.h"

#include <iomanip>
#include <sstream>

#include "biomech/tactile_classifier.h"
#include "causact/version.h"
#include "objects/action_recognition.h"
#include "objects/object_catalog.h"

namespace causact {

using nlohmann::json;

namespace {

json segmentJson(const SegmentParameters& s) {
  return {{"length_m", s.length},
          {"mass_kg", s.mass},
          {"com_from_proximal_m", s.comDistance()},
          {"inertia_about_com_kg_m2", s.inertiaAboutCom()},
          {"radius_m", s.radius}};
}

json vec3(const SimTK::Vec3& v) { return json::array({v[0], v[1], v[2]}); }

}  // namespace

json describeModel(const WorldParameters& world, const Camera& eye,
                   const TableWorkspace& workspace) {
  const ArmHand body(world.arm, world.hand);
  const ArmParameters& a = body.arm();
  const HandParameters& h = body.hand();

  json joints = json::array();
  const char* names[3] = {"shoulder_azimuth", "shoulder_pitch", "elbow_flexion"};
  for (int j = 0; j < 3; ++j)
    joints.push_back({{"name", names[j]},
                      {"range_rad", {a.range[j].low, a.range[j].high}},
                      {"rest_rad", a.rest[j]}});

  json taxels = json::object();
  int taxelTotal = 0;
  for (const auto& [region, count] : body.taxels().countsByRegion()) {
    taxels[region] = count;
    taxelTotal += count;
  }
  json regions = json::array();
  for (const SkinRegion& r : body.taxels().regions)
    regions.push_back({{"name", r.name}, {"skin", toString(r.skin)}});
  json digits = json::array();
  for (const DigitParameters& d : h.digits)
    digits.push_back({{"name", d.name},
                      {"phalanges", 2},
                      {"lengths_m", {d.proximalLength, d.distalLength}},
                      {"rest_flexion_rad", {d.restBase, d.restDistal}},
                      {"stiffness_N_m_per_rad", {d.baseStiffness, d.distalStiffness}}});

  const ActionRecognitionParams recognition;
  json objects = json::array();
  for (const std::string& name : objectNames()) {
    const ObjectDescription d = describeObject(name);
    json params = json::object();
    for (const ObjectParameter& p : d.parameters) params[p.key] = {{"value", p.value}, {"unit", p.unit}};
    json o = {{"name", d.name}, {"event", nullptr}, {"parameters", params}};
    if (d.event) {
      o["event"] = toString(*d.event);
      o["event_threshold"] = recognition.threshold(*d.event);
      o["event_full_scale"] = recognition.fullScale(*d.event);
    }
    objects.push_back(o);
  }

  const TactileParameters tp;
  return {
      {"version", kVersion},
      {"world_revision", kWorldRevision},
      {"frame", "W: origin on the table top below the shoulder; x forward, y left, z up"},
      {"arm",
       {{"actuated_dofs", ArmHand::kActuatedDofs},
        {"shoulder_W_m", a.shoulder_W},
        {"joints", joints},
        {"upper_arm", segmentJson(a.upperArm)},
        {"forearm", segmentJson(a.forearm)},
        {"anthropometry", "Winter (2009) Table 4.1, H = 1.75 m, M = 70 kg"}}},
      {"hand",
       {{"passive_dofs", body.passiveDofs()},
        {"wrist", {{"dofs", 2}, {"stiffness_N_m_per_rad", h.wristStiffness}}},
        {"digits", digits},
        {"mass_kg", h.mass()},
        {"taxels", taxels},
        {"taxel_total", taxelTotal},
        {"regions", regions},
        {"thresholds_N", {{"pad", h.padThreshold}, {"palm", h.palmThreshold}, {"back", h.backThreshold}}}}},
      {"tactile_classes",
       {{"grasp", {{"min_force_N", tp.graspMinForce}, {"opposition_cos_below", tp.graspOppositionCos},
                   {"hold_s", tp.graspHoldTime}, {"score_full_squeeze_N", tp.graspForceScale}}},
        {"slap", {{"min_palm_force_N", tp.slapMinPalmForce}, {"max_duration_s", tp.slapMaxDuration},
                  {"score_full_scale_N", tp.slapForceScale}}},
        {"punch", {{"min_knuckle_force_N", tp.punchMinForce}, {"score_full_scale_N", tp.punchForceScale}}}}},
      {"objects", objects},
      {"eye",
       {{"position", vec3(eye.eye)},
        {"target", vec3(eye.target)},
        {"fov_y_deg", eye.fovYDeg},
        {"resolution", {eye.width, eye.height}}}},
      {"workspace",
       {{"min_radius_m", workspace.minRadius},
        {"max_radius_m", workspace.maxRadius},
        {"min_azimuth_rad", workspace.minAzimuth},
        {"max_azimuth_rad", workspace.maxAzimuth}}},
      {"gravity_m_per_s2", world.gravity ? world.gravityAcceleration : 0.0},
  };
}

std::string formatModel(const json& m) {
  std::ostringstream s;
  s << std::setprecision(4);
  s << "causact " << m["version"].get<std::string>() << "\n"
    << "frame   " << m["frame"].get<std::string>() << "\n\n"
    << "arm     " << m["arm"]["actuated_dofs"] << " actuated DOFs (" << m["arm"]["anthropometry"].get<std::string>()
    << ")\n";
  for (const auto& j : m["arm"]["joints"])
    s << "        " << j["name"].get<std::string>() << "  range [" << j["range_rad"][0] << ", "
      << j["range_rad"][1] << "] rad, rest " << j["rest_rad"] << " rad\n";
  s << "hand    " << m["hand"]["passive_dofs"] << " passive DOFs, " << m["hand"]["taxel_total"]
    << " taxels, mass " << m["hand"]["mass_kg"].get<double>() << " kg\n";
  for (const auto& [region, count] : m["hand"]["taxels"].items())
    s << "        " << region << ": " << count << "\n";
  s << "objects\n";
  for (const auto& o : m["objects"])
    s << "        " << o["name"].get<std::string>() << "  event: "
      << (o["event"].is_null() ? std::string("none") : o["event"].get<std::string>()) << "\n";
  s << "eye     at " << m["eye"]["position"] << " looking at " << m["eye"]["target"] << ", fov "
    << m["eye"]["fov_y_deg"] << " deg, " << m["eye"]["resolution"][0] << "x"
    << m["eye"]["resolution"][1] << " px\n";
  return s.str();
}

}  // namespace causact
