// The action-recognition module: perceives an object's event from the object's
// own motion alone (paper §2.3.3, "action recognition pathway"; Appendix,
// Algorithm 3 "if Action recognition system detects an action a").
//
// Hand-defined, as in the paper. It sees only the object's displacement time
// series (SceneObject::displacement), never the hand, so an object pushed by an
// external force with nothing near it is recognised just the same: that
// independence is what makes bend, open and squash causative.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "objects/object_event.h"

namespace causact {

/// How one event is recognised in the displacement of the object that affords it.
///
/// An event is recognised when the displacement reaches `threshold`; a light touch that
/// moves an object a couple of degrees or millimetres stays below it. Its magnitude is
/// normalised by `fullScale`: score = min(1, peak / fullScale), in [threshold/fullScale, 1].
struct EventCriterion {
  ObjectEvent event;   ///< the event this row recognises
  std::string object;  ///< SceneObject::name() of the object that affords it
  double threshold;    ///< displacement that is the event [`unit`]
  double fullScale;    ///< displacement that scores 1 [`unit`]
  std::string unit;    ///< unit of the object's displacement: "rad" or "m"
};

/// The action-recognition module's table: one row per event. The door's events score
/// lower than the others' (choice measured: docs/experiments.md, "action-recognition full
/// scales").
struct ActionRecognitionParams {
  /// Bend: lever |θ|; open: door φ; squash: plate compression.
  std::array<EventCriterion, 3> criteria = {{
      {ObjectEvent::Bend, "lever", 15.0 * 3.14159265358979323846 / 180.0,
       45.0 * 3.14159265358979323846 / 180.0, "rad"},
      {ObjectEvent::Open, "door", 20.0 * 3.14159265358979323846 / 180.0,
       60.0 * 3.14159265358979323846 / 180.0, "rad"},
      {ObjectEvent::Squash, "plates", 0.02, 0.05, "m"},
  }};

  /// The row of `e`.
  /// @throws std::invalid_argument if the table has no row for `e`.
  const EventCriterion& criterion(ObjectEvent e) const;
  /// Threshold of `e` in its displacement unit ([rad] or [m]).
  double threshold(ObjectEvent e) const { return criterion(e).threshold; }
  /// Full scale of `e` in its displacement unit ([rad] or [m]).
  double fullScale(ObjectEvent e) const { return criterion(e).fullScale; }
};

/// One sample of an object's displacement (SceneObject::displacement).
struct DisplacementSample {
  double time;          ///< [s]
  double displacement;  ///< [rad] or [m], 0 at rest, positive toward the event
};

/// What the module perceived over a trial.
struct EventReport {
  std::optional<ObjectEvent> event;  ///< the recognised event, nullopt if none
  double score = 0.0;        ///< min(1, peak/fullScale) if recognised, else 0
  double peak = 0.0;         ///< largest displacement seen [rad] or [m] (≥ 0)
  double timeOfEvent = -1.0; ///< first threshold crossing [s] (interpolated); −1 if none
};

/// Streaming recogniser for one trial on one object: feed samples in time order.
class EventMonitor {
 public:
  /// `afforded` is the object's SceneObject::affordedEvent(): the only event its
  /// displacement can mean; nullopt (the cylinder) never reports an event.
  explicit EventMonitor(std::optional<ObjectEvent> afforded,
                        const ActionRecognitionParams& params = {});

  /// Adds a sample; times must not decrease.
  /// @throws std::invalid_argument if time goes backwards.
  void observe(double time, double displacement);
  /// The report over all samples so far.
  EventReport report() const;
  /// Forgets all samples (next trial).
  void reset();

 private:
  std::optional<ObjectEvent> afforded_;
  ActionRecognitionParams params_;
  bool hasSample_ = false;
  double lastTime_ = 0.0;
  double lastDisplacement_ = 0.0;
  double peak_ = 0.0;
  double timeOfEvent_ = -1.0;
};

/// Recognises the event of a whole sampled trial (EventMonitor over `samples`).
EventReport recognizeEvent(std::optional<ObjectEvent> afforded,
                           const std::vector<DisplacementSample>& samples,
                           const ActionRecognitionParams& params = {});

}  // namespace causact
