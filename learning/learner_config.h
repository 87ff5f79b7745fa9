// Every parameter of the learner's three stages (paper Appendix, Algorithms 1–3), with defaults
// and units, and a tiny `smoke` preset for tests and CI.
//
// The rates quoted below compare settings at the seen locations and at validation locations
// (drawn as scripts/draw-validation-locations.py draws them), never at the unseen ones.
// Those of the simple and causative stages were measured while the noise-free cascade still
// fed raw activations from one network to the next (cascade.h): they rank settings under
// that evaluation, and the rates themselves are lower than today's.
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
/// default eye reports over the reachable region (centroid x −0.78…0.46, y −0.58…0.41,
/// depth 0.58…0.82 m) plus a margin, so the inputs use the whole of [−1, 1]; with the whole
/// retina and 0.2–1.5 m the depth, which carries the radius, spanned a fifth of it.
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
  /// Store size (paper: 200) [items]. A class-balanced store for the simple stage (when full,
  /// drop the oldest item of the most numerous tactile class, so the store kept every grasp:
  /// 77–127 of 672–746 logged items) did worse from the revision-7 reach models, seeds 1–4,
  /// seen (5 trials per cell) / 40 validation locations (3 per cell) [%]: 77.8/72.2,
  /// 87.8/75.6, 83.3/67.8, 85.6/71.7 against 80.0/69.4, 86.7/82.2, 84.4/78.9, 90.0/83.3
  /// (means 83.6/71.8 against 85.3/78.5; grasp 78.3/50.8 against 61.7/54.6). A store
  /// balanced over (seen location, class) instead, which caps the grasps at about a third,
  /// is the simple default since the probes and fed jitter (balancedStore). A balanced simple
  /// store of 400, from the world-revision-8 reach models, seeds 1–8, seen / 40 far validation
  /// locations: means 90.3/78.2 against 91.9/76.3 (far +1.9, paired t ≈ 1.0; README), not taken.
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
  /// plain teacher forcing (the reach network, one MLP, must keep 0). Simple stage, 0.5,
  /// from the revision-8 curricula's reach models, seeds 1–6, seen (5 trials per cell) /
  /// the 40 far validation locations (3 per cell) [%]: 63.3/71.7, 85.6/79.4, 87.8/67.2,
  /// 80.0/77.8, 73.3/66.7, 77.8/71.4 (means 78.0/72.4 against 84.3/69.2); far slap 84.2
  /// against 62.9, far grasp 36.9 against 50.7, seen grasp 51.7 against 60.0: alone not
  /// taken (with probes of grasps and slaps, the simple default: SimpleConfig::probes).
  /// With the balanced store it helps the grasps too: the default with the grasp items
  /// trained unjittered (slaps and punches at 0.5; a patch, not kept), seeds 1–6 as for
  /// balancedStore: 78.9/74.2, 86.7/63.9, 88.9/68.1, 80.0/64.2, 95.6/84.7, 87.8/81.1
  /// (means 86.3/72.7 against 90.7/76.1; grasp −13.3 seen, −17.5 far). More jitter does
  /// worse too: the default with 0.8, seeds 1–6: 85.6/64.7, 87.8/71.9, 70.0/62.5, 83.3/63.9,
  /// 78.9/64.4, 84.4/67.5 (means 81.7/65.8; seen −9.1, paired t −5.5; far −10.3, t −6.7;
  /// grasp −24.4 seen, −25.6 far), and so does less: 0.3, seeds 1–6: 71.1/62.5, 93.3/71.9,
  /// 78.9/76.9, 91.1/77.2, 83.3/80.3, 83.3/85.3 (means 83.5/75.7; seen −7.2, t −2.1; far
  /// −0.4; grasp −18.9 seen, −11.0 far).
  double fedJitter = 0.0;
  /// The replay store is balanced (ReplayStore): when full it drops the oldest item of its
  /// largest group, (seen location, class or event) for the simple and causative stages,
  /// instead of the oldest item. false is the paper's FIFO; the reach stage's items form one
  /// group, so there it is the FIFO either way. Simple stage, with its probes and fed
  /// jitter, from the world-revision-8 reach models, seeds 1–6, seen (5 trials per cell) /
  /// the 40 far validation locations (3 per cell) [%]: 93.3/74.4, 91.1/81.1, 85.6/71.4,
  /// 94.4/71.4, 86.7/73.1, 93.3/85.3 (means 90.7/76.1) against the FIFO's 85.6/70.0,
  /// 93.3/85.6, 77.8/63.6, 84.4/76.1, 85.6/74.2, 87.8/73.9 (85.7/73.9): seen +5.0 points
  /// (paired t ≈ 2.6), far +2.2 (t ≈ 0.8); far grasp 63.9 against 44.4, slap 72.1 against
  /// 84.3, punch 92.4 against 92.9; seen grasp 79.4 against 67.2. At the end the FIFO held
  /// 11–61 grasps of 200 (seed 1: none at three of the six seen locations, though 61 had been
  /// logged), the balanced store 55–67. (Those FIFO figures drew their validation jitter
  /// differently. The FIFO re-trained and evaluated as these were, seeds 1–4: 85.6/69.2,
  /// 87.8/79.7, 75.6/54.7, 78.9/78.1, means 81.9/70.4 against 91.1/74.6: seen +9.2 points
  /// (paired t 3.6), far +4.2 (t 0.9); far grasp +26.2 (t 5.2), slap −6.0, punch −7.7.) The
  /// simple default (SimpleConfig::replay); with probe chain 5 as well, seeds 1–4 gave 74.4/85.0,
  /// 90.0/79.4, 87.8/61.4, 84.4/76.4 (means 84.2/75.6 against 91.1/74.6 with chain 2;
  /// stopped there). The causative stage keeps the FIFO (not measured).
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
  /// on this). With settleEndsLast the rule also ends the last perturbation. Causative stage
  /// from one simple model, seeds 1–3, seen (5 per cell) / 40 validation locations [%]:
  ///   rule off (the paper)        93.3/84.2  82.2/73.3  82.2/66.7   mean 85.9/74.7
  ///   0.2 rad/s, 0.1 s, every Δ   87.8/73.3  98.9/78.3  90.0/75.0   mean 92.2/75.6
  ///   0.2 rad/s, 0.1 s, Δ1 only   93.3/76.7  98.9/75.0  90.0/83.3   mean 94.1/78.3
  /// Ending every Δ helps the door and costs the plates (validation 93.3 → 80.8 %), whose
  /// squash seems to come from a held, creeping Δ2 push; Δ1 only keeps most of the door's
  /// gain (validation 47.5 → 59.2 %) and the plates (90.8 %). Reach and simple trials have no
  /// perturbation that another follows, so the default leaves them as the paper's.
  double settleSpeed = 0.2;       ///< 0: never at rest [rad/s]
  double settleTime = 0.1;        ///< [s]
  bool settleEndsLast = false;    ///< the rule also ends the last perturbation, not only a Δ1
};

/// Stage 1: the reach network (paper §2.3.1, Algorithm 1).
struct ReachConfig {
  /// Training trials. 2000 (noise and threshold schedules over all of them): with 1000, the
  /// goal check left seed 1's network few items in the far row, and it touched in 23 of 30
  /// seen and 86 of 120 far validation trials; with 2000, in all (world revision 10).
  int trials = 2000;
  std::string object = "cylinder";    ///< target object name
  TrialParams trial;                  ///< its trials (d and the tolerance are unused: no perturbation)
  int hidden = 3;                     ///< hidden units (paper: 3)
  double initRange = 0.5;             ///< initial weights uniform in ±initRange
  PerceptRanges percept;
  /// Goal coding range: the logistic outputs 0…1 map onto it, and exploration noise is a
  /// fraction of it, reflected into it; the world clamps goals to the arm's ranges. The arm's
  /// ranges widened by 0.3 rad each side, so that touch postures near a joint limit (pitch up
  /// to 1.47 rad of 1.50 at the near edge, when that was the limit) are not targets deep in the
  /// logistic's saturation.
  JointRanges joints{{-1.35, -0.80, -0.30}, {1.70, 2.30, 2.80}};
  /// 50 passes over the store per retrain: with 5 the network stays under-fitted (touch
  /// rate of the noise-free training trials 700–1000: 64 % with 5, 81 % with 20, 86 % with 50).
  /// The noise reaches zero, and the threshold its final value, at the last trial: when they
  /// did so at trial 700, the 300 noise-free trials after it trained the network on its own
  /// touches only and its touch rate at 80 random validation locations fell to 74 %; annealed
  /// to the end it is 96 % (seed 1; locations then uniform by area, see SimulatedStageWorld).
  /// The logging threshold rises to 0.75, above a palm touch (0.5) and the back of the hand
  /// (0.25), so the last items are pad touches: with 0.3 the store kept palm and back touches
  /// to the end, and the network's goal at the near locations touched with the back of the
  /// hand. Seeds 1–3, 3 trials at each of the 40 validation locations: back-of-hand touches
  /// 37, 32, 36 of 120 with 0.3, 23, 4, 26 with 0.75; pad touches 71, 78, 69 → 84, 86, 88;
  /// touch rate 97.5, 100, 100 → 100 % (and 100 % at the seen locations). The simple stage
  /// trained from these goals, seen (5 per cell) / validation: 51.1/47.5, 45.6/35.8,
  /// 57.8/42.5 % from 0.3; 65.6/50.8, 75.6/61.7, 57.8/48.3 % from 0.75.
  ReplayParams replay{200, 0.5, 50, {1.0, 2000, AnnealShape::Linear, 3.0, AnnealClock::Trial},
                      {0.0, 0.75, 2000}};
  /// Log a touch only if a plain reach to its posture, run to the trial's end, neither fails
  /// nor grasps, slaps or punches: the network learns goals that touch (Algorithm 1 logs the
  /// best touch posture unchecked). With the force-share touch score (world revision 10) the
  /// logged pad touches far from the body hold the cylinder in the hand's C, and plain reaches
  /// to the learned goals grasped at 26.7 % of the seen and 31.7 % of the far validation trials
  /// (seeds 1–4); checked, at 3.3 and 0.8 % (README, "Which touch the reach stage learns
  /// from"). Each check is one more reach trial; a touch scoring below the trial's logging
  /// threshold, which would not be logged anyway, is not checked.
  bool checkTouchGoal = true;
  /// The goal check also refuses a touch whose posture, reached plainly, touches nothing
  /// (outcome touch_goal_none): a logged goal is then one that touches when reached. Measured
  /// and not taken (README, "Why the reach goal misses at seen6"): reach retrained, seeds
  /// 1–6, plain reaches touch in 175 of 180 seen (5 per cell) and 682 of 720 far validation
  /// trials (3 per cell; rich class in 1 and 25), against 166 / 693 (6 and 28 rich) without;
  /// but the simple stage trained from those goals carries over less: seen / far 95.6 / 86.4 %
  /// (grasp at far 72.5 %) against 92.6 / 93.7 % (89.9 %), all evaluated with seed 1.
  bool checkNeedsTouch = false;
};

/// Coarse-code settings shared by the cascades (paper §2.3.2).
struct CodeParams {
  /// Units per component (paper: 10). 16 in the simple stage (Δ resolution 0.1 rad instead
  /// of 0.16), from the world-revision-8 reach models, seeds 1–6, seen (5 trials per cell) /
  /// 40 far validation locations (3 per cell) [%]: 94.4/63.1, 97.8/79.2, 74.4/75.3, 93.3/63.1,
  /// 95.6/83.6, 96.7/84.7 (means 92.0/74.8 against 90.7/76.1; grasp 86.7/57.9 against
  /// 79.4/63.9): finer Δs fit the seen grasps and carry over less.
  int buckets = 10;
  double peak = 1.0;    ///< winner's activation
  double flank = 0.5;   ///< flanks' activation
};

/// Cross-location probes, an extension of Algorithms 2 and 3 (learning/location_probe.h):
/// after a trial logs an item, its perturbation is tried again, without noise, at another
/// seen location drawn at random (the same program or object requested); if that logs an
/// item too, the perturbation may be tried at a further one. Probe trials come on top of
/// the stage's `trials` and move neither the noise nor the threshold schedule.
///
/// Measured for the simple stage and not taken: from the world-revision-8 curricula's reach
/// models, seeds 1–6, seen (5 trials per cell) / the 40 far validation locations of
/// `draw-validation-locations.py --min-seen-gap 0.07` (3 per cell) [%], chain 2 gave
/// 84.4/71.1, 92.2/88.9, 80.0/61.7, 56.7/60.6, 88.9/73.6, 83.3/76.1 (means 80.9/72.0)
/// against 76.7/55.6, 84.4/83.6, 86.7/56.9, 91.1/69.2, 87.8/72.8, 78.9/76.9 (84.3/69.2):
/// 2.8 points more at the far locations (paired differences −8.6 … +15.5, t = 0.87, not
/// significant) for 3.4 fewer at the seen ones, with 958–1249 probe trials on top of the
/// 1500. Slap gained (far 74.3 against 62.9 %), grasp lost (45.1 against 50.7 %): probes of
/// punches succeed most often, and their items crowd the grasps out of the store (seed 4: 7
/// grasps of 200 items at the end against 50, and 0 % grasp at the seen locations). In place
/// (`inPlace`), seeds 1–4: 84.4/72.5, 88.9/69.4, 92.2/55.0, 80.0/69.7 (means 86.4/66.7
/// against 84.7/66.3), no gain.
struct ProbeParams {
  /// Probes an explored item may lead to, one after another (0: the paper's algorithm).
  int chain = 0;
  /// A probe's item takes the place of the store's oldest item of the same class or event
  /// when the store is full, so probes do not change the store's mix of classes (which
  /// exploration sets, as in the paper); false drops the oldest item, as for any item. A
  /// balanced store (ReplayParams::balancedStore) treats a probe's item as any other.
  bool inPlace = false;
  /// The classes (simple stage: grasp, slap, punch) or objects (causative stage) whose
  /// logged items are probed; empty: every one. Simple stage, chain 2, only grasp and slap
  /// (so that probed punches cannot crowd the grasps out), seeds 1–6 as above: 80.0/77.5,
  /// 97.8/76.9, 76.7/78.1, 72.2/75.6, 82.2/47.2, 84.4/61.7 (means 82.2/69.5 against
  /// 84.3/69.2), with 377–482 probe trials; alone not taken (with fed jitter, the simple
  /// default: SimpleConfig::probes). Seed 5's far punches fell to 38 %: the
  /// network gave seen4's slapping Δ between seen4 and seen5 (README).
  std::vector<std::string> only;
  /// Simple stage: the classes whose explored items are swept and never chained (not even
  /// when a chained probe of another class produces them)
  /// (makeSweepProbe: tried at every other seen location, whether or not the class recurs),
  /// and whose items, when their sweep ends, record k, the seen locations where the class
  /// recurred (ReplayItem::coverage), and weigh (1 − coverageWeight) + coverageWeight · k /
  /// k_max in retraining, k_max being the largest coverage among the items of their (seen
  /// location, class) group (ReplayItem::weight, a factor on the score): of the Δs that
  /// grasp at a location, those that grasp at more seen locations weigh more, and a location
  /// where none grasps elsewhere keeps its own at full weight. Off by default. The unseen
  /// grasps follow such Δs: in the six balanced-store models (above), the share of grasp
  /// probes that grasped (9, 32, 11, 21, 7, 11 %) goes with their unseen grasp rates (10, 83,
  /// 30, 50, 27, 30 %; rank correlation 0.94). Sweeping grasps (weight 0.75, slaps chained as
  /// before), from the world-revision-8 reach models, seeds 1–6, seen (5 trials per
  /// cell) / the 40 far validation locations (3 per cell) [%]: 78.9/79.4, 81.1/88.1, 88.9/78.1,
  /// 85.6/73.1, 67.8/71.4, 85.6/81.1 (means 81.3/78.5) against 90.7/76.1 for the default:
  /// far +2.4 points (paired t 1.3; grasp +9.4, t 2.1; seeds 1–4 +5.1, t 4.2), seen −9.4
  /// (t −3.1; grasp −15.6); 748–984 probe trials instead of 420–484.
  /// Not taken: it loses the seen target. Scaling the scores by k / n instead of k / k_max
  /// (n seen locations), seeds 1–4, gave 78.3/79.0 (far +4.4, t 0.8; seen −12.8, t −4.0):
  /// where no Δ grasps at several seen locations, that starved the grasps that work at one.
  std::vector<std::string> sweep;
  double coverageWeight = 0.0;  ///< in [0, 1]; 0: every item weighs 1
  /// Simple stage: what a sweep's probe trials log. All: what they produce, as any trial
  /// does (the swept class where it recurs, and any other rich class that occurs).
  /// SweptClass: the swept class where it recurs, nothing else (a Δ chosen for a grasp
  /// elsewhere that punches here is not logged as this location's punch). Nothing: a
  /// sweep only measures its Δ's coverage, which weighs the explored item it came from, so
  /// that every item in the store is one that exploration found at its own location.
  /// Nothing, with grasps swept at weight 0.75 (slaps chained), from the same reach models
  /// and evaluation as coverageWeight above, seeds 1–6, seen / far [%]: 87.8/66.7,
  /// 92.2/80.3, 93.3/73.9, 77.8/91.9, 70.0/66.7, 90.0/74.2 (means 85.2/75.6) against
  /// 90.7/76.1 for the default: far −0.5 points (paired t −0.1; grasp −2.6), seen −5.6
  /// (t −1.4); 692–1007 probe trials. Not taken: weighing a location's own grasps by where
  /// else they grasp does not carry them further; the far gain of All came from the items
  /// sweeps log at the other locations. SweptClass, likewise, seeds 1–4 (stopped there):
  /// 85.6/71.1, 87.8/80.8, 81.1/76.7, 93.3/55.8 (means 86.9/71.1 against 91.1/74.6): seen
  /// −4.2 (t −3.0; grasp −15.8), far −3.5 (t −0.8; grasp +1.0, punch −11.7). Not taken.
  enum class SweepLogging { All, SweptClass, Nothing };
  SweepLogging sweepLogs = SweepLogging::All;
  /// Simple stage: the classes whose explored items wait for confirmation: the item's Δ is
  /// tried once more, without noise, at the same seen location and a fresh placement draw,
  /// and only if it produces the class again are both trials' items logged (the chain, if
  /// the class has one, starts from the confirming trial). A Δ at the edge of its class's
  /// region, which a centimetre of placement loses, is not logged at all. Off by default.
  /// Grasps confirmed, from the world-revision-8 reach models, seeds 1–6, seen (5 trials
  /// per cell) / the 40 far validation locations (3 per cell) [%]: 78.9/77.8, 91.1/76.4,
  /// 76.7/67.8, 88.9/71.4, 75.6/62.8, 90.0/92.2 (means 83.5/74.7) against 90.7/76.1 for the
  /// default: seen −7.2 points (paired t −3.3; grasp −20.6), far −1.4 (grasp −14.6); 73–88 %
  /// of the explored grasps were confirmed. Not taken. A likely cause, not measured: each
  /// confirmed Δ fills two places of its (location, grasp) group of the balanced store, so
  /// the group holds fewer distinct Δs.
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
  /// Training trials (over the seen locations). 2500, with noise and threshold stretched to
  /// match, did worse from the revision-7 reach models, seeds 1–4, seen (5 trials per cell)
  /// / 40 validation locations (3 per cell) [%]: 72.2/66.4, 93.3/74.7, 80.0/70.6, 83.3/66.4
  /// against 80.0/69.4, 86.7/82.2, 84.4/78.9, 90.0/83.3 (means 82.2/69.5 against 85.3/78.5).
  /// Again with the balanced store, probes and fed jitter, from the world-revision-8 reach
  /// models, seeds 1–4, seen (5 per cell) / 40 far validation locations / their balanced set
  /// (3 per cell): 88.9/77.8/75.6, 94.4/77.5/75.8, 88.9/66.1/66.7, 88.9/53.6/48.6 (means
  /// 90.3/68.8/66.7 against 91.1/74.6/74.5; far grasp 45.0 against 61.5; seed 4's far
  /// punches 40.8), with 3190–3352 trials in all: more trials do not carry grasps further.
  /// 1000, likewise stretched: 86.7/77.8/81.1, 81.1/68.6/71.4, 80.0/64.4/67.2,
  /// 84.4/79.4/83.6 (means 83.1/72.6/75.8; seen grasp 61.7 against 82.5).
  int trials = 1500;
  std::string object = "cylinder";    ///< target object name
  /// Its trials (the tolerance is unused: one perturbation). d stays 10 cm: the causative
  /// stage's 5 cm (below), measured here from the revision-7 reach models, seeds 1–3, seen
  /// (5 trials per cell) / 40 validation locations (3 per cell) [%], gave 82.2/73.3,
  /// 94.4/86.7, 74.4/61.7 against 80.0/69.4, 86.7/82.2, 84.4/78.9 (means 83.7/73.9 against
  /// 83.7/76.8); 3 cm gave 81.1/62.5 at seed 1.
  TrialParams trial;
  /// Hidden units per cascade network (paper: 15). From the world-revision-6 curricula's
  /// reach models, seeds 1–3, seen (5 trials per cell) / 40 validation locations (3 per
  /// cell) [%]: 15 gave 70.0/54.2, 93.3/77.5, 83.3/64.4 (mean 82.2/65.4); 30 gave 76.7/59.2,
  /// 82.2/73.1, 80.0/56.9 (mean 79.6/63.1), unlike the causative networks (below). 6, so
  /// that the networks share Δs between seen locations instead of fitting each one's own, from
  /// the world-revision-8 reach models, seeds 1–6, seen / 40 far validation locations
  /// (`--min-seen-gap 0.07`, 3 per cell): 78.9/79.7, 78.9/91.7, 85.6/59.4, 78.9/69.2,
  /// 77.8/62.2, 87.8/67.5 (means 81.3/71.6 against the default's 90.7/76.1; grasp 67.2/49.0).
  int hidden = 15;
  double initRange = 0.5;
  CodeParams code;
  PerturbationRanges perturbation;    ///< range of Δ
  /// Goal input scaled from these to [−1, 1]. Ranges twice as wide about their centres,
  /// which halve the input's spread between locations, so that the networks might share Δs
  /// between seen locations (README: a Δ that slaps at more seen locations slaps at more
  /// unseen ones), did worse from the revision-7 reach models, seeds 1–4, seen (5 trials per
  /// cell) / 40 validation locations (3 per cell) [%]: 76.7/69.7, 91.1/80.3, 91.1/67.2,
  /// 73.3/70.0 against 80.0/69.4, 86.7/82.2, 84.4/78.9, 90.0/83.3 (means 83.1/71.8 against
  /// 85.3/78.5; grasp at validation 39.0 against 54.6). Ranges fitted to the seen goals
  /// (lo −0.95, 0.85, 0.70, hi 0.60, 1.90, 1.85 rad), which spread them about 2.5 times as
  /// far, did worse too: 65.6/52.2, 90.0/71.4 at seeds 1 and 2 against 80.0/69.4, 86.7/82.2
  /// (not run further).
  JointRanges goalRanges;
  /// Each trial's placement is a seen location moved by up to this much in W x and in y
  /// (uniform) [m]: an object set down by hand never stands twice on the same spot, and the
  /// evaluation repeats its trials at the same jitter. 0 trains at the exact locations. 0.02
  /// and 0.03, from the world-revision-8 reach models, seeds 1–6, seen / 40 far validation
  /// locations (`--min-seen-gap 0.07`, 3 per cell): means 88.3/76.9 and 88.7/75.2 against
  /// 90.7/76.1.
  double placementJitter = 0.01;
  /// Cross-location probes (learning/location_probe.h) of grasps and slaps, chain 2, with
  /// replay.fedJitter 0.5: together (each alone did not help, ProbeParams, ReplayParams),
  /// from the world-revision-8 curricula's reach models, seeds 1–6, seen (5 trials per cell)
  /// / the 40 far validation locations of `draw-validation-locations.py --min-seen-gap 0.07`
  /// (3 per cell) [%]: 85.6/70.0, 93.3/85.6, 77.8/63.6, 84.4/76.1, 85.6/74.2, 87.8/73.9
  /// (means 85.7/73.9) against 76.7/55.6, 84.4/83.6, 86.7/56.9, 91.1/69.2, 87.8/72.8,
  /// 78.9/76.9 (84.3/69.2): far +4.7 points (paired t ≈ 1.9), seen +1.4; far grasp 44.4,
  /// slap 84.3, punch 92.9 %; 419–499 probe trials on top of the 1500.
  ProbeParams probes{2, false, {"grasp", "slap"}, {}, 0.0};
  /// As for the reach stage, noise and threshold reach their end at the last trial; 20
  /// passes per retrain (the reach network under-fitted with 5; not measured separately here).
  /// Two trials per update, so two worlds run them at once; a batch waits for its slower
  /// trial, and trial times are skewed, so two threads take 1.35 × less time, not 2 × (120
  /// trials, seed 1: 38.3 s on one thread, 28.4 s on two). The reach stage keeps the paper's
  /// one (validation touch rate, seeds 1 and 2: 99 %, 96 % with one; 93 %, 96 % with two).
  /// Learning rate 0.1: with 0.3 every retrain (20 passes, items in random order) moved the
  /// network so far that its choice at a goal could flip between the modes its items hold
  /// (seed 1: seen5 punch Δ pitch 0.25 in its last trials, 0.70 after the last retrains).
  /// Simple stage from one reach model, seeds 1–3, seen (5 trials per cell) / 40 validation
  /// locations: 0.3 gave 41.1/35.0, 52.2/40.0, 54.4/49.2 %; 0.1 gave 51.1/47.5, 52.2/40.8,
  /// 53.3/47.5 % (the causative stage keeps 0.3, below). 5 passes instead of 20, so that
  /// the networks saturate less and interpolate between seen locations, did not carry over
  /// better (revision 6, seeds 1–3 as for `hidden`): 66.7/55.0, 80.0/65.8, 77.8/68.9 %
  /// (mean 74.8/63.2 against 82.2/65.4). The logging threshold rises to 0.3; with slap
  /// and punch scored against 200 and 80 N (world revision 7) a final 0.5 logged 571 items
  /// instead of 674 and did worse at seed 1: 77.8/64.7 % against 80.0/69.4 % (not run further).
  /// The store is balanced over (seen location, class) (ReplayParams::balancedStore).
  ReplayParams replay{200, 0.1, 20, {1.0, 1500, AnnealShape::Linear, 3.0, AnnealClock::Trial},
                      {0.0, 0.3, 1500}, 2, 0.5, true};
  // Measured and not taken: exploring, in half the trials, around the network's Δ for another
  // seen location's goal (drawn at random) instead of this one's, so that Δs that work at
  // several seen locations would be logged at each (seeds 1–4 as for `goalRanges`):
  // 66.7/67.5, 90.0/84.7, 85.6/69.4, 87.8/79.2 % (means 82.5/75.2 against 85.3/78.5).
};

/// An articulated object of stage 3 and the event it affords (evaluation: success).
struct CausativeObject {
  std::string name;            ///< object (and category) name
  CausativeAction affords;     ///< its event
};

/// Stage 3: the causative-action and plan activation networks (paper §2.3.3, Algorithm 3).
struct CausativeConfig {
  /// Training trials (over seen locations × objects). 2500, with noise and threshold
  /// stretched to match, did worse from the revision-6 curricula's models, seeds 1 and 2,
  /// seen (5 per cell) / 40 validation locations (1 per cell): 87.8/78.3 and 86.7/74.2 %
  /// against 93.3/83.3 and 94.4/78.3 % with 1500.
  int trials = 1500;
  /// Its trials, with a removal distance d of 5 cm instead of the other stages' 10. The
  /// distance is from the palm centre to the object's reference point (the door panel's
  /// centre), so with 10 cm Δ2 usually ended as the fingers met the object, and the arm went
  /// on toward the goal, a touch: a door opened only when the hand's approach carried it
  /// through, and the learned actions were needles (README). With 5 cm Δ2 pushes on after the
  /// hand meets the object. From the revision-6 curricula's simple models, seeds 1–3, seen
  /// (5 per cell) / 40 validation locations (1 per cell) [%]: 91.1/83.3, –/78.3, –/82.5
  /// (seeds 2 and 3 were 94.4 % seen in their curricula) → 98.9/85.8, 97.8/91.7, 97.8/84.2
  /// (validation mean 81.4 → 87.2; door 64.2 → 85.0, lever 84.2 → 90.8, plates 95.8 →
  /// 85.8). 7 cm gave 93.3/83.3, 96.7/81.7, 100/86.7 (validation mean 83.9; door 73.3,
  /// lever 84.2, plates 94.2). 3 cm, from the revision-7 reach models (the causative stage
  /// uses no simple network, so the figures for 5 cm hold for them), gave 96.7/92.5,
  /// 92.2/85.0, 95.6/82.5 (validation mean 86.7; door 76.7, lever 88.3, plates 95.0).
  TrialParams trial = [] {
    TrialParams t;
    t.removalDistance = 0.05;
    return t;
  }();
  std::vector<CausativeObject> objects{{"lever", CausativeAction::Bend},
                                       {"door", CausativeAction::Open},
                                       {"plates", CausativeAction::Squash}};
  /// Hidden units per cascade network (6 networks: Δ1, Δ2); the paper gives 15 for the
  /// simple network and no number here. From the seed-1 curriculum's simple model, seeds
  /// 1–3, seen (5 per cell) / 40 validation locations [%]: 15 gave 93.3/76.7, 98.9/75.0,
  /// 90.0/83.3 (mean 94.1/78.3); 30 gave 88.9/83.3, 98.9/86.7, 91.1/87.5 (mean 93.0/85.8;
  /// door validation 55.0, 55.0, 67.5 → 62.5, 70.0, 80.0); 8 gave 77.8/79.2 (seed 1).
  /// The whole curriculum, seeds 1–3, at the paper's unseen locations: 67.8 → 68.9 %
  /// (door 41.1 → 34.4, lever 73.3 → 81.1, plates 88.9 → 91.1 %; README).
  int hidden = 30;
  double initRange = 0.5;
  CodeParams code;
  PerturbationRanges delta1;          ///< range of Δ1
  PerturbationRanges delta2;          ///< range of Δ2
  JointRanges goalRanges;             ///< goal input scaled from these to [−1, 1]
  /// As SimpleConfig::placementJitter [m]. 0.02, measured as `trials`, seeds 1–3: 82.2/84.2,
  /// 85.6/80.8, 76.7/80.0 % against 93.3/83.3, 94.4/78.3, 94.4/82.5 % (means 81.5/81.7
  /// against 94.0/81.4; door at validation 82.5, 50.0, 50.0 against 67.5, 50.0, 75.0 %).
  double placementJitter = 0.01;
  /// Cross-location probes (learning/location_probe.h), chain 2: each logged (Δ1, Δ2) is
  /// tried at up to two other seen locations on the same object. From the world-revision-8
  /// curricula's reach models, seeds 1–4, seen (5 trials per cell) / the 40 far validation
  /// locations of `draw-validation-locations.py --min-seen-gap 0.07` (3 per cell) [%]:
  /// 93.3/93.1, 98.9/86.9, 96.7/93.9, 100/96.4 (means 97.2/92.6) against 97.8/80.0,
  /// 96.7/81.7, 93.3/88.9, 90.0/85.3 without (94.4/84.0): far +5.0 … +13.1 points at every
  /// seed (door 93.8 against 81.7, lever 85.6 against 84.6, plates 98.3 against 85.6), with
  /// 1280–1473 probe trials on top of the 1500 (measured in calls of 100 exploration
  /// trials, before a stage became one call; README).
  ProbeParams probes{2, false, {}, {}, 0.0};
  /// Two trials per update, as for the simple stage. Learning rate 0.3: 0.1 (seeds 1, 2,
  /// from one simple model) fitted the seen locations better, 84.4 and 78.9 % against 58.9
  /// and 74.4 %, but carried over worse to the 40 validation locations, 53.3 and 67.5 %
  /// against 65.0 and 71.7 %.
  /// The logging threshold rises to 0.5. An event scores at least threshold / full scale
  /// (ActionRecognitionParams: 1/3 for bend and open, 0.4 for squash), so a final 0.3 never
  /// refused an event; 0.5 keeps only the clearer ones (an open of 30°, a bend of 22.5°, a
  /// squash of 2.5 cm). From the same simple models, seeds 1–3, seen (5 per cell) / 40
  /// validation locations: 76.7/53.3, 65.6/50.0, 76.7/54.2 % with 0.3; 78.9/52.5,
  /// 71.1/69.2, 74.4/57.5 % with 0.5 (means 73.0/52.5 → 74.8/59.7 %).
  ReplayParams replay{200, 0.3, 20, {1.0, 1500, AnnealShape::Linear, 3.0, AnnealClock::Trial},
                      {0.0, 0.5, 1500}, 2, 0.0};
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

}  // namespace causact::learning
