// Every parameter of the learner's three stages (paper Appendix, Algorithms 1–3), with defaults
// and units, and a tiny `smoke` preset for tests and CI. The measured rates behind the defaults
// (choice measured: docs/experiments.md, "how the learner's rates were measured").
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "learning/plan_activation.h"
#include "learning/schedules.h"
#include "learning/stage_world.h"

namespace causact::learning {

/// Arm joint ranges (azimuth, pitch, elbow) [rad]; networks code goals over them.
/// Defaults: biomech's ArmParameters ranges.
struct JointRanges {
  std::array<double, 3> lo{-1.05, -0.50, 0.0};  ///< [rad]
  std::array<double, 3> hi{1.40, 2.00, 2.50};   ///< [rad]
};

/// Ranges over which the reach network's inputs are scaled to [−1, 1]. Defaults: what the
/// default eye reports over the reachable region plus a margin, so the inputs use the whole
/// of [−1, 1] (choice measured: docs/experiments.md, "reach percept ranges").
struct PerceptRanges {
  std::array<double, 3> lo{-0.85, -0.65, 0.55};  ///< centroid x, y [1]; depth [m]
  std::array<double, 3> hi{0.55, 0.50, 0.85};    ///< centroid x, y [1]; depth [m]
};

/// Range of each perturbation component (coarse-coded over it) [rad].
struct PerturbationRanges {
  std::array<double, 3> lo{-0.8, -0.8, -0.8};  ///< [rad]
  std::array<double, 3> hi{0.8, 0.8, 0.8};     ///< [rad]
};

/// How logged items are replayed (Appendix: "after each trial, the network is trained on all
/// the logged training items").
struct ReplayParams {
  /// Store size (paper: 200) [items]
  /// (choice measured: docs/experiments.md, "simple replay store: class-balanced, and 400 items").
  std::size_t storeCapacity = 200;
  double learningRate = 0.5;        ///< SGD rate at score 1; an item's rate is rate × score [1]
  int epochsPerRetrain = 5;         ///< passes over the store after each logged trial
  NoiseSchedule noise;              ///< exploration noise
  ThresholdSchedule threshold;      ///< minimum score to log
  /// Trials planned with the same network before learning from them (trial_batches.h):
  /// 1 is the paper's loop; 2 lets two worlds run a batch at once.
  int trialsPerUpdate = 1;
  /// Cascade stages only (Cascade::train): the probability that a target component's code
  /// fed on to the later networks in a training step is its neighbouring bucket's [1]; 0 is
  /// plain teacher forcing (the reach network, one MLP, must keep 0)
  /// (choice measured: docs/experiments.md, "simple fed jitter").
  double fedJitter = 0.0;
  /// The replay store is balanced (ReplayStore): when full it drops the oldest item of its
  /// largest group, (seen location, class or event) for the simple and causative stages,
  /// instead of the oldest item. false is the paper's FIFO; the reach stage's items form one
  /// group, so there it is the FIFO either way
  /// (choice measured: docs/experiments.md, "simple balanced store").
  bool balancedStore = false;
};

/// The closed-loop trial a stage runs (paper §2.2; Appendix Algorithms 1–3). The paper
/// leaves these to the simulation; ours are its defaults (control/trial.h,
/// control/perturbation_schedule.h).
struct TrialParams {
  double duration = 2.0;          ///< "maximum time" of a trial [s]
  double removalDistance = 0.10;  ///< d: palm-centre-to-target distance that removes the last perturbation [m]
  double reachTolerance = 0.05;   ///< joint-angle error norm at which goal + Δ1 counts as reached ("θ = θp") [rad]
  /// A perturbation that Δ2 follows (Algorithm 3's Δ1) also ends once the arm has been at
  /// rest short of its posture, joint speed below settleSpeed for settleTime: an object or a
  /// joint limit in the way (PerturbationSchedule; the paper, whose arm reaches θp, is silent
  /// on this). With settleEndsLast the rule also ends the last perturbation. Reach and simple
  /// trials have no perturbation that another follows
  /// (choice measured: docs/experiments.md, "causative settle rule").
  double settleSpeed = 0.2;       ///< 0: never at rest [rad/s]
  double settleTime = 0.1;        ///< [s]
  bool settleEndsLast = false;    ///< the rule also ends the last perturbation, not only a Δ1
};

/// Exploration where the reach network misses, an extension of Algorithm 1 (amplitude 0:
/// off, the paper's schedule alone). A trial's noise is max(schedule, amplitude ·
/// min(1, m / misses)), m = trials among the last `window` that touched nothing (or failed)
/// at the schedule's noise, with a network input within `radius` of this trial's (a miss
/// at the raised noise does not count: it would keep the noise up). Late in the stage, when the
/// schedule's noise is near zero, a region whose goals touch nothing would otherwise log
/// nothing and never be corrected (docs/experiments.md, "What the store holds at the end").
struct MissNoiseParams {
  double amplitude = 0.0;  ///< noise where the network misses [fraction of the goal range]
  int window = 200;        ///< trials a miss counts for
  double radius = 0.2;     ///< neighbourhood in the network's input space (each component −1…1) [1]
  int misses = 3;          ///< misses in the neighbourhood that give the full amplitude
};

/// Stage 1: the reach network (paper §2.3.1, Algorithm 1).
struct ReachConfig {
  /// Training trials; the noise and threshold schedules run over all of them
  /// (choice measured: docs/experiments.md, "reach trials").
  int trials = 2000;
  std::string object = "cylinder";    ///< target object name
  TrialParams trial;                  ///< its trials (d and the tolerance are unused: no perturbation)
  int hidden = 3;                     ///< hidden units (paper: 3)
  double initRange = 0.5;             ///< initial weights uniform in ±initRange
  PerceptRanges percept;
  /// Goal coding range [rad]: the logistic outputs 0…1 map onto it, and exploration noise is
  /// a fraction of it, reflected into it; the world clamps goals to the arm's ranges. The arm's
  /// ranges widened by 0.3 rad each side, so that touch postures near a joint limit are not
  /// targets deep in the logistic's saturation
  /// (choice measured: docs/experiments.md, "reach goal range").
  JointRanges joints = [] {
    JointRanges r;
    r.lo = {-1.35, -0.80, -0.30};
    r.hi = {1.70, 2.30, 2.80};
    return r;
  }();
  /// 50 passes over the store per retrain; noise and threshold reach their end at the last
  /// trial; the logging threshold rises to 0.75, above a palm touch (0.5) and the back of the
  /// hand (0.25), so the last items are pad touches
  /// (choice measured: docs/experiments.md, "reach replay: passes, annealing, threshold").
  ReplayParams replay = [] {
    ReplayParams r;
    r.learningRate = 0.5;
    r.epochsPerRetrain = 50;
    r.noise.annealSteps = 2000;
    r.threshold.final = 0.75;
    r.threshold.riseTrials = 2000;
    return r;
  }();
  /// Log a touch only if a plain reach to its posture, run to the trial's end, neither fails
  /// nor grasps, slaps or punches: the network learns goals that touch (Algorithm 1 logs the
  /// best touch posture unchecked). Each check is one more reach trial; a touch scoring below
  /// the trial's logging threshold, which would not be logged anyway, is not checked
  /// (choice measured: docs/experiments.md, "reach touch-goal check").
  bool checkTouchGoal = true;
  /// The goal check also refuses a touch whose posture, reached plainly, touches nothing
  /// (outcome touch_goal_none): a logged goal is then one that touches when reached
  /// (choice measured: docs/experiments.md, "reach goal check needs a touch").
  bool checkNeedsTouch = false;
  MissNoiseParams missNoise;  ///< more noise where recent trials missed (off by default)
};

/// Coarse-code settings shared by the cascades (paper §2.3.2).
struct CodeParams {
  /// Units per component (paper: 10) (choice measured: docs/experiments.md, "simple code buckets").
  int buckets = 10;
  double peak = 1.0;    ///< winner's activation
  double flank = 0.5;   ///< flanks' activation
};

/// Cross-location probes, an extension of Algorithms 2 and 3 (learning/location_probe.h):
/// after a trial logs an item, its perturbation is tried again, without noise, at another
/// seen location drawn at random (the same program or object requested); if that logs an
/// item too, the perturbation may be tried at a further one. Probe trials come on top of
/// the stage's `trials` and move neither the noise nor the threshold schedule.
/// (choice measured: docs/experiments.md, "simple probes alone").
struct ProbeParams {
  /// Probes an explored item may lead to, one after another (0: the paper's algorithm).
  int chain = 0;
  /// A probe's item takes the place of the store's oldest item of the same class or event
  /// when the store is full, so probes do not change the store's mix of classes (which
  /// exploration sets, as in the paper); false drops the oldest item, as for any item. A
  /// balanced store (ReplayParams::balancedStore) treats a probe's item as any other.
  bool inPlace = false;
  /// The classes (simple stage: grasp, slap, punch) or objects (causative stage) whose
  /// logged items are probed; empty: every one
  /// (choice measured: docs/experiments.md, "simple probes of grasps and slaps only").
  std::vector<std::string> only;
  /// Simple stage: the classes whose explored items are swept and never chained (not even
  /// when a chained probe of another class produces them)
  /// (makeSweepProbe: tried at every other seen location, whether or not the class recurs),
  /// and whose items, when their sweep ends, record k, the seen locations where the class
  /// recurred (ReplayItem::coverage), and weigh (1 − coverageWeight) + coverageWeight · k /
  /// k_max in retraining, k_max being the largest coverage among the items of their (seen
  /// location, class) group (ReplayItem::weight, a factor on the score): of the Δs that
  /// grasp at a location, those that grasp at more seen locations weigh more, and a location
  /// where none grasps elsewhere keeps its own at full weight. Off by default
  /// (choice measured: docs/experiments.md, "simple sweeps and coverage weight").
  std::vector<std::string> sweep;
  double coverageWeight = 0.0;  ///< in [0, 1]; 0: every item weighs 1
  /// Simple stage: what a sweep's probe trials log. All: what they produce, as any trial
  /// does (the swept class where it recurs, and any other rich class that occurs).
  /// SweptClass: the swept class where it recurs, nothing else (a Δ chosen for a grasp
  /// elsewhere that punches here is not logged as this location's punch). Nothing: a
  /// sweep only measures its Δ's coverage, which weighs the explored item it came from, so
  /// that every item in the store is one that exploration found at its own location
  /// (choice measured: docs/experiments.md, "simple sweep logging").
  enum class SweepLogging { All, SweptClass, Nothing };
  SweepLogging sweepLogs = SweepLogging::All;
  /// Simple stage: the classes whose explored items wait for confirmation: the item's Δ is
  /// tried once more, without noise, at the same seen location and a fresh placement draw,
  /// and only if it produces the class again are both trials' items logged (the chain, if
  /// the class has one, starts from the confirming trial). A Δ at the edge of its class's
  /// region, which a centimetre of placement loses, is not logged at all. Off by default
  /// (choice measured: docs/experiments.md, "simple confirmations").
  std::vector<std::string> confirm = {};

  bool covers(const std::string& name) const {
    return only.empty() || std::find(only.begin(), only.end(), name) != only.end();
  }
  bool sweeps(const std::string& name) const {
    return std::find(sweep.begin(), sweep.end(), name) != sweep.end();
  }
  bool confirms(const std::string& name) const {
    return std::find(confirm.begin(), confirm.end(), name) != confirm.end();
  }
};

/// Stage 2: the simple-action network (paper §2.3.2, Algorithm 2).
struct SimpleConfig {
  /// Training trials (over the seen locations)
  /// (choice measured: docs/experiments.md, "simple trials").
  int trials = 1500;
  std::string object = "cylinder";    ///< target object name
  /// Its trials (the tolerance is unused: one perturbation); d stays 10 cm
  /// (choice measured: docs/experiments.md, "simple removal distance").
  TrialParams trial;
  /// Hidden units per cascade network (paper: 15)
  /// (choice measured: docs/experiments.md, "simple hidden units").
  int hidden = 15;
  double initRange = 0.5;
  CodeParams code;
  PerturbationRanges perturbation;    ///< range of Δ
  /// Goal input scaled from these to [−1, 1] [rad]
  /// (choice measured: docs/experiments.md, "simple goal input ranges").
  JointRanges goalRanges;
  /// Each trial's placement is a seen location moved by up to this much in W x and in y
  /// (uniform) [m]: an object set down by hand never stands twice on the same spot, and the
  /// evaluation repeats its trials at the same jitter. 0 trains at the exact locations
  /// (choice measured: docs/experiments.md, "simple placement jitter").
  double placementJitter = 0.01;
  /// Cross-location probes (learning/location_probe.h) of grasps and slaps, chain 2, with
  /// replay.fedJitter 0.5 (choice measured: docs/experiments.md, "simple probes with fed jitter").
  ProbeParams probes = [] {
    ProbeParams p;
    p.chain = 2;
    p.only = {"grasp", "slap"};
    return p;
  }();
  /// Noise and threshold reach their end at the last trial; 20 passes per retrain; two
  /// trials per update, so two worlds run them at once; learning rate 0.1; the logging
  /// threshold rises to 0.3; the store is balanced over (seen location, class)
  /// (choice measured: docs/experiments.md, "simple replay: rate, passes, batch, threshold").
  ReplayParams replay = [] {
    ReplayParams r;
    r.learningRate = 0.1;
    r.epochsPerRetrain = 20;
    r.noise.annealSteps = 1500;
    r.threshold.final = 0.3;
    r.threshold.riseTrials = 1500;
    r.trialsPerUpdate = 2;
    r.fedJitter = 0.5;
    r.balancedStore = true;
    return r;
  }();
  // Exploring around another seen location's Δ: not taken
  // (choice measured: docs/experiments.md, "simple exploration around another location's Δ").
};

/// An articulated object of stage 3 and the event it affords (evaluation: success).
struct CausativeObject {
  std::string name;            ///< object (and category) name
  CausativeAction affords;     ///< its event
};

/// Stage 3: the causative-action and plan activation networks (paper §2.3.3, Algorithm 3).
struct CausativeConfig {
  /// Training trials (over seen locations × objects)
  /// (choice measured: docs/experiments.md, "causative trials").
  int trials = 1500;
  /// Its trials, with a removal distance d of 5 cm instead of the other stages' 10: the
  /// distance is from the palm centre to the object's reference point (the door panel's
  /// centre), and with 5 cm Δ2 pushes on after the hand meets the object
  /// (choice measured: docs/experiments.md, "causative removal distance").
  TrialParams trial = [] {
    TrialParams t;
    t.removalDistance = 0.05;
    return t;
  }();
  std::vector<CausativeObject> objects{{"lever", CausativeAction::Bend},
                                       {"door", CausativeAction::Open},
                                       {"plates", CausativeAction::Squash}};
  /// Hidden units per cascade network (6 networks: Δ1, Δ2); the paper gives 15 for the
  /// simple network and no number here
  /// (choice measured: docs/experiments.md, "causative hidden units").
  int hidden = 30;
  double initRange = 0.5;
  CodeParams code;
  PerturbationRanges delta1;          ///< range of Δ1
  PerturbationRanges delta2;          ///< range of Δ2
  JointRanges goalRanges;             ///< goal input scaled from these to [−1, 1]
  /// As SimpleConfig::placementJitter [m]
  /// (choice measured: docs/experiments.md, "causative placement jitter").
  double placementJitter = 0.01;
  /// Cross-location probes (learning/location_probe.h), chain 2: each logged (Δ1, Δ2) is
  /// tried at up to two other seen locations on the same object
  /// (choice measured: docs/experiments.md, "causative probes").
  ProbeParams probes = [] {
    ProbeParams p;
    p.chain = 2;
    return p;
  }();
  /// Two trials per update, as for the simple stage; learning rate 0.3; the logging
  /// threshold rises to 0.5, so only the clearer events are logged
  /// (choice measured: docs/experiments.md, "causative replay: rate and threshold").
  ReplayParams replay = [] {
    ReplayParams r;
    r.learningRate = 0.3;
    r.epochsPerRetrain = 20;
    r.noise.annealSteps = 1500;
    r.threshold.final = 0.5;
    r.threshold.riseTrials = 1500;
    r.trialsPerUpdate = 2;
    return r;
  }();
  int planHidden = 6;                 ///< plan activation hidden units
  double planLearningRate = 0.5;      ///< plan activation SGD rate at score 1
  int planStepsPerEvent = 20;         ///< plan activation SGD steps per recognised event
};

/// The whole learner.
struct LearnerConfig {
  ReachConfig reach;
  SimpleConfig simple;
  CausativeConfig causative;
};

/// Items each stage of the paper preset logs over its trials (makePaperLearnerConfig).
inline constexpr int kPaperReachLoggedItems = 400;
inline constexpr int kPaperSimpleLoggedItems = 620;
inline constexpr int kPaperCausativeLoggedItems = 580;

/// Defaults above.
inline LearnerConfig makeDefaultLearnerConfig() { return {}; }

/// A few trials per stage (noise and threshold schedules shortened to match): for tests and CI.
inline LearnerConfig makeSmokeLearnerConfig() {
  LearnerConfig c;
  c.reach.trials = 12;
  c.reach.replay.noise.annealSteps = 8;
  c.reach.replay.threshold.riseTrials = 8;
  // A dozen trials cannot wait for pad touches: the smoke stage logs any touch above 0.3.
  c.reach.replay.threshold.final = 0.3;
  c.reach.replay.epochsPerRetrain = 2;
  c.simple.trials = 12;
  c.simple.replay.noise.annealSteps = 8;
  c.simple.replay.threshold.riseTrials = 8;
  c.simple.replay.epochsPerRetrain = 2;
  c.causative.trials = 12;
  c.causative.replay.noise.annealSteps = 8;
  c.causative.replay.threshold.riseTrials = 8;
  c.causative.replay.epochsPerRetrain = 2;
  c.causative.planStepsPerEvent = 5;
  return c;
}

/// The paper's algorithms with every extension of ours that can be switched off switched
/// off (docs/paper-preset.md; the world-level departures that cannot be are listed there):
/// no cross-location probes, no fed jitter, the FIFO store of 200, no placement jitter, the
/// reach stage's touches logged unchecked (Algorithm 1), no settle rule (Algorithm 3's Δ1
/// runs until θ = θp), one trial per update, hidden layers of 3 (reach, §2.3.1) and 15 (the
/// cascades, §2.3.2; the paper gives no size for the causative network's, so it is the
/// simple network's), and the noise reduced after each logged item (Algorithms 1–3). The
/// noise clock's length per stage is the number of items that stage logs over its trials
/// with the noise annealed over the trials instead, so that it ends near the stage's end
/// (choice measured: docs/experiments.md, "paper preset noise clock").
inline LearnerConfig makePaperLearnerConfig() {
  LearnerConfig c;
  const auto paperReplay = [](ReplayParams& r, int loggedItems) {
    r.storeCapacity = 200;
    r.trialsPerUpdate = 1;
    r.fedJitter = 0.0;
    r.balancedStore = false;
    r.noise.clock = AnnealClock::LoggedItem;
    r.noise.annealSteps = loggedItems;
  };
  c.reach.hidden = 3;
  c.reach.checkTouchGoal = false;
  c.reach.checkNeedsTouch = false;
  paperReplay(c.reach.replay, kPaperReachLoggedItems);
  c.simple.hidden = 15;
  c.simple.placementJitter = 0.0;
  c.simple.probes = ProbeParams{};
  paperReplay(c.simple.replay, kPaperSimpleLoggedItems);
  c.causative.hidden = 15;
  c.causative.placementJitter = 0.0;
  c.causative.probes = ProbeParams{};
  c.causative.trial.settleSpeed = 0.0;
  c.causative.trial.settleEndsLast = false;
  paperReplay(c.causative.replay, kPaperCausativeLoggedItems);
  return c;
}

}  // namespace causact::learning
