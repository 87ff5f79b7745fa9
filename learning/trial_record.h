// One row of a stage's learning curve (Algorithms 1–3), and its CSV form.
#pragma once

#include <array>
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "learning/stage_world.h"

namespace causact::learning {

/// What happened in one training (or evaluation) trial.
struct TrialRecord {
  int trial = 0;                       ///< trial index within the stage, from 0
  std::string location;                ///< location name
  double x = 0;                        ///< location, W x [m]
  double y = 0;                        ///< location, W y [m]
  std::string request;                 ///< "reach", the program, or the object
  std::string outcome;                 ///< "touch"/"none", the rich class, or the event
  bool success = false;                ///< touched / class == program / event == afforded
  double score = 0;                    ///< outcome score [0–1]
  double noise = 0;                    ///< exploration noise amplitude used [fraction of range]
  double threshold = 0;                ///< logging threshold in force [score units]
  bool logged = false;                 ///< an item was logged
  std::size_t storeSize = 0;           ///< items in the replay store after the trial
  bool failed = false;                 ///< the world reported a simulation failure
  SimulationNote simulation;           ///< the world's label of it, and any fallback's reason
  std::string enabled;                 ///< network the motor program enabled ("simple"/"causative"/"")
  std::array<double, 3> goal{};        ///< goal motor state [rad]
  std::vector<double> perturbation;    ///< Δ (3) or Δ1, Δ2 (6) applied [rad]
  std::array<double, 3> planningInput{};///< action-planning units fed to the causative network
  int perturbationsEnded = 0;          ///< perturbation phases that ended in the trial (0…2)
  bool probe = false;                  ///< a cross-location probe, not an exploration (location_probe.h)

  bool operator==(const TrialRecord& o) const {
    return trial == o.trial && location == o.location && x == o.x && y == o.y &&
           request == o.request &&
           outcome == o.outcome && success == o.success && score == o.score &&
           noise == o.noise && threshold == o.threshold && logged == o.logged &&
           storeSize == o.storeSize && failed == o.failed && simulation == o.simulation &&
           enabled == o.enabled &&
           goal == o.goal && perturbation == o.perturbation && planningInput == o.planningInput &&
           perturbationsEnded == o.perturbationsEnded && probe == o.probe;
  }
};

/// `s` as one CSV field: as it is, or quoted with its quotes doubled if it holds a comma, a
/// quote or a line break.
std::string csvField(const std::string& s);

/// Writes a header line and one row per record:
/// trial,location,x,y,request,outcome,success,score,noise,threshold,logged,store_size,failed,enabled,
/// goal_az,goal_pitch,goal_elbow [rad], delta1_az..delta2_elbow [rad] (empty where the stage has
/// no such perturbation): enough to re-run any trial from its row; perturbations_ended; probe
/// (1 for a cross-location probe); failure (the world's label of a failure, e.g. "diverged"),
/// fallback_reason (why a second integration made the record; quoted as CSV needs).
void writeLearningCurveCsv(std::ostream& out, const std::vector<TrialRecord>& records);

/// Header of the goal and perturbation columns, without a leading comma.
inline constexpr const char* kGoalAndPerturbationColumns =
    "goal_az,goal_pitch,goal_elbow,"
    "delta1_az,delta1_pitch,delta1_elbow,delta2_az,delta2_pitch,delta2_elbow";
/// The record's goal and perturbation values (17 digits, enough to re-run the trial), each
/// after a comma; empty where the stage has no such perturbation.
void writeGoalAndPerturbation(std::ostream& out, const TrialRecord& r);

/// Fraction of successful records in [begin, end) (0 for an empty range).
double calcSuccessRate(const std::vector<TrialRecord>& records, std::size_t begin,
                       std::size_t end);

}  // namespace causact::learning
