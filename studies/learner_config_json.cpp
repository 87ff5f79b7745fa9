// The learner's configuration as JSON. Each parameter struct has one field table,
// fields(v, s, ...): its JSON keys, the members they hold and their bounds. JsonWriter runs a
// table to write a struct, JsonReader runs the same table to read a file's values onto a
// struct and check them, so every key is spelled once.
#include "studies/learner_config_json.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <type_traits>
#include <utility>

#include "control/trial.h"
#include "learning/motor_programs.h"
#include "studies/cli_errors.h"

namespace causact {

using nlohmann::json;
using namespace learning;

namespace {

/// Whole-number bounds [lo, hi].
struct Count {
  long long lo, hi;
};

/// Real bounds [lo, hi], or (lo, hi] with `openLo`.
struct Interval {
  double lo, hi;
  bool openLo = false;
  const char* unit = "";  ///< named after the bounds in a message
};
Interval closed(double lo, double hi, const char* unit = "") { return {lo, hi, false, unit}; }
Interval aboveTo(double lo, double hi, const char* unit = "") { return {lo, hi, true, unit}; }

/// A store the model file loader (learning/model_file.cpp) reads back: at most 10^6 items.
constexpr Count kStoreCapacity{1, 1000000};
/// Hidden units: the loader reads networks of up to 10^6 weights per layer, and no network
/// here has more than 1000 inputs or outputs.
constexpr Count kHidden{1, 1000};
constexpr Count kTrials{1, 1000000};
constexpr Count kScheduleLength{0, 10000000};  ///< 0: no noise, or the final threshold at once
const Interval kRangeEnd = closed(-10, 10);     ///< an end of a coded or scaled range
/// An end of a perturbation range [rad]: with goals inside the joint ranges, goal + Δ stays
/// within the margin every trial accepts (validateTrialSpec).
const Interval kPerturbationEnd = closed(-kGoalMargin, kGoalMargin);

/// Context of a stage's replay table: its network is a cascade (fed jitter allowed) or not.
struct ReplayRules {
  bool cascade;
};

/// Context of a stage's probe table: what `only`, `sweep` and `confirm` may name.
struct ProbeRules {
  std::vector<std::string> names;  ///< the stage's classes or objects
  std::string noun;                ///< "classes" or "objects", for messages
  bool sweeps;                     ///< sweeps and confirmations allowed (simple stage only)
};

template <class E>
using Names = std::initializer_list<std::pair<E, const char*>>;

// The field tables, defined below the visitors.
template <class V> void fields(V& v, TrialParams& t);
template <class V> void fields(V& v, NoiseSchedule& n);
template <class V> void fields(V& v, ThresholdSchedule& t);
template <class V> void fields(V& v, ReplayParams& r, const ReplayRules& rules);
template <class V> void fields(V& v, JointRanges& r);
template <class V> void fields(V& v, PerceptRanges& r);
template <class V> void fields(V& v, PerturbationRanges& r);
template <class V> void fields(V& v, CodeParams& c);
template <class V> void fields(V& v, ProbeParams& p, const ProbeRules& rules);
template <class V> void fields(V& v, MissNoiseParams& m);
template <class V> void fields(V& v, ReachConfig& c);
template <class V> void fields(V& v, SimpleConfig& c);
template <class V> void fields(V& v, CausativeConfig& c);
template <class V> void fields(V& v, LearnerConfig& c);

/// Writes every field of a table into a JSON object; checks are not run.
class JsonWriter {
 public:
  explicit JsonWriter(json& out) : out_(out) {}

  template <class T, class Bounds>
  void number(const char* key, T& value, const Bounds&) { out_[key] = value; }
  void flag(const char* key, bool& value) { out_[key] = value; }
  void text(const char* key, std::string& value) { out_[key] = value; }
  void names(const char* key, std::vector<std::string>& value, const ProbeRules&) {
    out_[key] = value;
  }
  void triple(const char* key, std::array<double, 3>& value, const Interval&) { out_[key] = value; }
  template <class E>
  void choice(const char* key, E& value, Names<E> names) {
    for (const auto& [e, name] : names)
      if (e == value) out_[key] = name;
  }
  template <class S, class... Context>
  void section(const char* key, S& s, const Context&... context) {
    json sub = json::object();
    JsonWriter w(sub);
    fields(w, s, context...);
    out_[key] = std::move(sub);
  }
  void check(bool, const std::string&) {}
  void checkSection(bool, const std::string&) {}

 private:
  json& out_;
};

std::string formatNumber(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

std::string describe(const Interval& b) {
  std::string s = std::string(b.openLo ? "(" : "[") + formatNumber(b.lo) + ", " +
                  formatNumber(b.hi) + "]";
  return *b.unit ? s + " " + b.unit : s;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// Reads the fields a JSON object holds onto a struct, keeps the others, checks every
/// field's value (read or kept), and refuses keys the table does not have. Messages name
/// the field's full path, e.g. 'reach.replay.store_capacity'.
class JsonReader {
 public:
  JsonReader(const json& in, std::string path, std::set<const void*>& assigned)
      : in_(in), path_(std::move(path)), assigned_(assigned) {}

  template <class T>
  void number(const char* key, T& value, const Count& b) {
    static_assert(std::is_integral_v<T>);
    const std::string must = " must be an integer in [" + std::to_string(b.lo) + ", " +
                             std::to_string(b.hi) + "]";
    if (const json* j = find(key)) {
      long long v = 0;
      if (j->is_number_unsigned()) {
        const auto u = j->get<std::uint64_t>();
        if (u > static_cast<std::uint64_t>(b.hi)) fail(key, must + ", not " + j->dump());
        v = static_cast<long long>(u);
      } else if (j->is_number_integer()) {
        v = j->get<std::int64_t>();
      } else {
        fail(key, must + ", not " + j->dump());
      }
      if (v < b.lo || v > b.hi) fail(key, must + ", not " + j->dump());
      value = static_cast<T>(v);
      assigned_.insert(&value);
    }
    const auto v = static_cast<long long>(value);
    if (v < b.lo || v > b.hi) fail(key, must + ", not " + std::to_string(v));
  }
  void number(const char* key, double& value, const Interval& b) {
    if (const json* j = find(key)) {
      if (!j->is_number()) fail(key, " must be a number in " + describe(b));
      value = j->get<double>();
      assigned_.insert(&value);
    }
    if (!within(value, b)) fail(key, " must lie in " + describe(b));
  }
  void flag(const char* key, bool& value) {
    if (const json* j = find(key)) {
      if (!j->is_boolean()) fail(key, " must be true or false");
      value = j->get<bool>();
    }
  }
  void text(const char* key, std::string& value) {
    if (const json* j = find(key)) {
      if (!j->is_string()) fail(key, " must be a string");
      value = j->get<std::string>();
    }
  }
  /// A list of names, each one of rules.names.
  void names(const char* key, std::vector<std::string>& value, const ProbeRules& rules) {
    const std::string known = "the stage's " + rules.noun + " (" + joinNames(rules.names) + ")";
    if (const json* j = find(key)) {
      if (!j->is_array() ||
          !std::all_of(j->begin(), j->end(), [](const json& e) { return e.is_string(); }))
        fail(key, " must be a list of " + known);
      value = j->get<std::vector<std::string>>();
    }
    for (const std::string& n : value)
      if (std::find(rules.names.begin(), rules.names.end(), n) == rules.names.end())
        fail(key, " names '" + n + "', not one of " + known);
  }
  void triple(const char* key, std::array<double, 3>& value, const Interval& b) {
    const std::string must = " must be a list of 3 numbers in " + describe(b);
    if (const json* j = find(key)) {
      if (!j->is_array() || j->size() != 3 ||
          !std::all_of(j->begin(), j->end(), [](const json& e) { return e.is_number(); }))
        fail(key, must);
      value = j->get<std::array<double, 3>>();
    }
    for (double x : value)
      if (!within(x, b)) fail(key, must);
  }
  template <class E>
  void choice(const char* key, E& value, Names<E> names) {
    if (const json* j = find(key)) {
      bool named = false;
      for (const auto& [e, name] : names)
        if (j->is_string() && j->get<std::string>() == name) {
          value = e;
          named = true;
        }
      if (!named) {
        std::string list;
        std::size_t i = 0;
        for (const auto& entry : names)
          list += std::string(i++ == 0 ? "" : i == names.size() ? " or " : ", ") + "\"" +
                  entry.second + "\"";
        fail(key, " must be " + list);
      }
    }
  }
  template <class S, class... Context>
  void section(const char* key, S& s, const Context&... context) {
    static const json empty = json::object();
    const json* j = find(key);
    if (j && !j->is_object()) fail(key, " must be an object");
    JsonReader r(j ? *j : empty, at(key), assigned_);
    fields(r, s, context...);
    r.refuseUnknownKeys();
  }
  /// `ok`, or refuse the field visited last: "'<its path>'" + what.
  void check(bool ok, const std::string& what) const {
    if (!ok) fail(last_, what);
  }
  /// `ok`, or refuse the section: "'<its path>'" + what.
  void checkSection(bool ok, const std::string& what) const {
    if (!ok) throw BadInput("--config: '" + path_ + "'" + what);
  }
  void refuseUnknownKeys() const {
    for (const auto& item : in_.items())
      if (!visited_.count(item.key()))
        throw BadInput("--config: unknown key '" + at(item.key()) + "'");
  }

 private:
  static bool within(double x, const Interval& b) {
    return (b.openLo ? x > b.lo : x >= b.lo) && x <= b.hi;
  }
  const json* find(const char* key) {
    last_ = key;
    visited_.insert(key);
    const auto it = in_.find(key);
    return it == in_.end() ? nullptr : &*it;
  }
  std::string at(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw BadInput("--config: '" + at(key) + "'" + what);
  }

  const json& in_;
  std::string path_;
  std::set<const void*>& assigned_;  ///< the numbers the file set (their addresses)
  std::set<std::string> visited_;
  std::string last_;
};

// --- the tables ---

template <class V>
void fields(V& v, TrialParams& t) {
  // the bounds are those validateTrialSpec enforces
  v.number("duration_s", t.duration, aboveTo(0, 60, "s"));
  v.number("removal_distance_m", t.removalDistance, closed(0, 1, "m"));
  v.number("reach_tolerance_rad", t.reachTolerance, aboveTo(0, 1, "rad"));
  v.number("settle_speed_rad_s", t.settleSpeed, closed(0, 10, "rad/s"));
  v.number("settle_time_s", t.settleTime, aboveTo(0, 60, "s"));
  v.flag("settle_ends_last", t.settleEndsLast);
}

template <class V>
void fields(V& v, NoiseSchedule& n) {
  v.number("initial", n.initial, closed(0, 10));
  v.number("anneal_steps", n.annealSteps, kScheduleLength);
  v.choice("shape", n.shape,
           {{AnnealShape::Linear, "linear"}, {AnnealShape::Exponential, "exponential"}});
  v.number("sharpness", n.sharpness, aboveTo(0, 100));
  v.choice("clock", n.clock, {{AnnealClock::Trial, "trial"}, {AnnealClock::LoggedItem, "logged_item"}});
}

template <class V>
void fields(V& v, ThresholdSchedule& t) {
  v.number("initial", t.initial, closed(0, 1));
  v.number("final", t.final, closed(0, 1));
  v.number("rise_trials", t.riseTrials, kScheduleLength);
}

template <class V>
void fields(V& v, ReplayParams& r, const ReplayRules& rules) {
  v.number("store_capacity", r.storeCapacity, kStoreCapacity);
  v.number("learning_rate", r.learningRate, aboveTo(0, 10));
  v.number("epochs_per_retrain", r.epochsPerRetrain, Count{0, 10000});
  v.number("trials_per_update", r.trialsPerUpdate, Count{1, 64});
  v.number("fed_jitter", r.fedJitter, closed(0, 1));
  v.check(rules.cascade || r.fedJitter == 0.0, " must be 0 (the reach network is no cascade)");
  v.flag("balanced_store", r.balancedStore);
  v.section("noise", r.noise);
  v.section("threshold", r.threshold);
}

/// {"lo": [3], "hi": [3]}, each end within `end`, every lo below its hi.
template <class V, class Ranges>
void rangeFields(V& v, Ranges& r, const Interval& end = kRangeEnd) {
  v.triple("lo", r.lo, end);
  v.triple("hi", r.hi, end);
  for (int k = 0; k < 3; ++k)
    v.checkSection(r.lo[k] < r.hi[k], ": lo[" + std::to_string(k) + "] must be below hi[" +
                                          std::to_string(k) + "]");
}
template <class V> void fields(V& v, JointRanges& r) { rangeFields(v, r); }
template <class V> void fields(V& v, PerceptRanges& r) { rangeFields(v, r); }
template <class V> void fields(V& v, PerturbationRanges& r) { rangeFields(v, r, kPerturbationEnd); }

template <class V>
void fields(V& v, CodeParams& c) {
  v.number("buckets", c.buckets, Count{3, 100});
  v.number("peak", c.peak, aboveTo(0, 10));
  v.number("flank", c.flank, closed(0, 10));
  v.check(c.flank < c.peak, " must be below peak");
}

template <class V>
void fields(V& v, ProbeParams& p, const ProbeRules& rules) {
  const std::string simpleOnly = " (only the simple stage sweeps)";
  v.number("chain", p.chain, Count{0, 16});
  v.flag("in_place", p.inPlace);
  v.names("only", p.only, rules);
  v.names("sweep", p.sweep, rules);
  v.check(rules.sweeps || p.sweep.empty(), " must be empty" + simpleOnly);
  v.number("coverage_weight", p.coverageWeight, closed(0, 1));
  v.check(rules.sweeps || p.coverageWeight == 0.0, " must be 0" + simpleOnly);
  using SweepLogging = ProbeParams::SweepLogging;
  v.choice("sweep_logs", p.sweepLogs,
           {{SweepLogging::All, "all"}, {SweepLogging::SweptClass, "swept_class"},
            {SweepLogging::Nothing, "nothing"}});
  v.check(rules.sweeps || p.sweepLogs == SweepLogging::All, " must be \"all\"" + simpleOnly);
  v.names("confirm", p.confirm, rules);
  v.check(rules.sweeps || p.confirm.empty(), " must be empty (only the simple stage confirms)");
  for (const std::string& n : p.confirm)
    v.checkSection(!p.sweeps(n), " both sweeps and confirms '" + n + "'; choose one");
}

/// Why `object` cannot be a stage's target, or "" if it can.
std::string findTargetProblem(const std::string& object) {
  try {
    if (object == "none") return "a stage needs a target object";
    validateObjectName(object);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

template <class V>
void fields(V& v, MissNoiseParams& m) {
  v.number("amplitude", m.amplitude, closed(0, 10));
  v.number("window", m.window, Count{1, 10000000});
  v.number("radius", m.radius, closed(0, 10));
  v.number("misses", m.misses, Count{1, 1000});
}

template <class V>
void fields(V& v, ReachConfig& c) {
  v.number("trials", c.trials, kTrials);
  v.text("object", c.object);
  v.check(findTargetProblem(c.object).empty(), ": " + findTargetProblem(c.object));
  v.section("trial", c.trial);
  v.number("hidden", c.hidden, kHidden);
  v.section("percept", c.percept);
  v.section("goal_range_rad", c.joints);
  v.number("init_range", c.initRange, closed(0, 10));
  v.section("replay", c.replay, ReplayRules{false});
  v.flag("check_touch_goal", c.checkTouchGoal);
  v.flag("check_needs_touch", c.checkNeedsTouch);
  v.section("miss_noise", c.missNoise);
}

template <class V>
void fields(V& v, SimpleConfig& c) {
  v.number("trials", c.trials, kTrials);
  v.text("object", c.object);
  v.check(findTargetProblem(c.object).empty(), ": " + findTargetProblem(c.object));
  v.section("trial", c.trial);
  v.number("hidden", c.hidden, kHidden);
  v.section("goal_input_range_rad", c.goalRanges);
  v.number("init_range", c.initRange, closed(0, 10));
  v.section("code", c.code);
  v.section("perturbation_rad", c.perturbation);
  v.number("placement_jitter_m", c.placementJitter, closed(0, 0.05, "m"));
  std::vector<std::string> classes;
  for (SimpleProgram p : {SimpleProgram::Grasp, SimpleProgram::Slap, SimpleProgram::Punch})
    classes.emplace_back(getName(p));
  v.section("probes", c.probes, ProbeRules{classes, "classes", true});
  v.section("replay", c.replay, ReplayRules{true});
}

template <class V>
void fields(V& v, CausativeConfig& c) {
  v.number("trials", c.trials, kTrials);
  v.section("trial", c.trial);
  v.number("hidden", c.hidden, kHidden);
  v.section("goal_input_range_rad", c.goalRanges);
  v.number("init_range", c.initRange, closed(0, 10));
  v.section("code", c.code);
  v.section("delta1_rad", c.delta1);
  v.section("delta2_rad", c.delta2);
  v.number("placement_jitter_m", c.placementJitter, closed(0, 0.05, "m"));
  std::vector<std::string> objects;
  for (const CausativeObject& o : c.objects) objects.push_back(o.name);
  v.section("probes", c.probes, ProbeRules{objects, "objects", false});
  v.number("plan_hidden", c.planHidden, kHidden);
  v.number("plan_learning_rate", c.planLearningRate, aboveTo(0, 10));
  v.number("plan_steps_per_event", c.planStepsPerEvent, Count{0, 10000});
  v.section("replay", c.replay, ReplayRules{true});
}

template <class V>
void fields(V& v, LearnerConfig& c) {
  v.section("reach", c.reach);
  v.section("simple", c.simple);
  v.section("causative", c.causative);
}

/// The trial-count rule (learner_config_json.h): a schedule length the file left alone, in
/// a stage whose trial count it set, keeps the preset's fraction of the trials.
void followTrialCount(const std::set<const void*>& assigned, int presetTrials,
                      const ReplayParams& preset, const int& trials, ReplayParams& r) {
  if (!assigned.count(&trials)) return;
  const auto scale = [&](int presetLength) {
    return static_cast<int>(
        std::lround(static_cast<double>(presetLength) * trials / presetTrials));
  };
  if (!assigned.count(&r.noise.annealSteps)) r.noise.annealSteps = scale(preset.noise.annealSteps);
  if (!assigned.count(&r.threshold.riseTrials))
    r.threshold.riseTrials = scale(preset.threshold.riseTrials);
}

}  // namespace

json learnerConfigJson(const LearnerConfig& c) {
  LearnerConfig copy = c;  // the tables take mutable structs; writing changes nothing
  json j = json::object();
  JsonWriter w(j);
  fields(w, copy);
  return j;
}

LearnerConfig applyLearnerConfigJson(LearnerConfig preset, const json& overrides) {
  if (!overrides.is_object()) throw BadInput("--config: expected a JSON object");
  LearnerConfig c = preset;
  std::set<const void*> assigned;
  JsonReader r(overrides, "", assigned);
  fields(r, c);
  r.refuseUnknownKeys();
  followTrialCount(assigned, preset.reach.trials, preset.reach.replay, c.reach.trials,
                   c.reach.replay);
  followTrialCount(assigned, preset.simple.trials, preset.simple.replay, c.simple.trials,
                   c.simple.replay);
  followTrialCount(assigned, preset.causative.trials, preset.causative.replay,
                   c.causative.trials, c.causative.replay);
  return c;
}

std::optional<LearnerConfig> findLearnerPreset(const std::string& name) {
  if (name == "default") return makeDefaultLearnerConfig();
  if (name == "smoke") return makeSmokeLearnerConfig();
  if (name == "paper") return makePaperLearnerConfig();
  return std::nullopt;
}

LearnerConfig resolveLearnerConfigJson(json j, const std::string& where) {
  if (!j.is_object()) throw BadInput("--config: " + where + ": expected a JSON object");
  std::string preset = "default";
  if (j.contains("preset")) {
    if (!j["preset"].is_string()) throw BadInput("--config: 'preset' must be a string");
    preset = j["preset"].get<std::string>();
    j.erase("preset");
  }
  const std::optional<LearnerConfig> base = findLearnerPreset(preset);
  if (!base)
    throw BadInput("--config: preset '" + preset + "' is unknown (" + kLearnerPresetNames + ")");
  return applyLearnerConfigJson(*base, j);
}

LearnerConfig resolveLearnerConfig(const std::string& nameOrFile) {
  if (const std::optional<LearnerConfig> preset = findLearnerPreset(nameOrFile)) return *preset;
  if (!std::filesystem::exists(nameOrFile))
    throw BadInput("--config: '" + nameOrFile + "' is neither a preset (" + kLearnerPresetNames +
                   ") nor a file");
  std::ifstream in(nameOrFile);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw BadInput("--config: " + nameOrFile + ": " + e.what());
  }
  return resolveLearnerConfigJson(std::move(j), nameOrFile);
}

}  // namespace causact
