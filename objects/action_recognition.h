// The action-recognition module: perceives an object's event from the object's
// own motion alone (paper §2.3.3, "action recognition pathway"; Appendix,
// Algorithm 3 "if Action recognition system detects an action a").
//
// Hand-defined, as in the paper. It sees only the object's displacement time
// series (SceneObject::displacement), never the hand, so an object pushed by an
// external force with nothing near it is recognised just the same: that
// independence is what makes bend, open and squash causative.
#pragma once

#include <optional>
#include <vector>

#include "objects/object_event.h"

namespace causact {

/// Thresholds and full scales of the action-recognition module.
///
/// An event is recognised when the displacement reaches its threshold; a light
/// touch that moves an object a couple of degrees or millimetres stays below it.
/// score = min(1, peak / fullScale), so an event scores in [threshold/fullScale, 1].
///
/// The door's events score lower than the others: in the revision-6 seed-1 causative stage
/// the door's events scored 0.42 / 0.49 / 0.59 (quartiles), the plates' 0.98 / 1 / 1, and
/// its 200-item store ended with 33 opens against 99 squashes. Full scales that even this
/// out were measured and not taken (causative stage from the revision-6 curricula's simple
/// models, seeds 1–3, 40 validation locations, 1 trial per cell): open 40° with squash 6 cm
/// gave 84.2, 74.2, 85.0 % against 83.3, 78.3, 82.5 % (door 77.5, 45.0, 70.0 against 67.5,
/// 50.0, 75.0 %; the store ended with 54 opens); open 40° alone, seed 1, 74.2 %.
struct ActionRecognitionParams {
  double bendThreshold = 15.0 * 3.14159265358979323846 / 180.0;  ///< lever |θ| [rad]
  double bendFullScale = 45.0 * 3.14159265358979323846 / 180.0;  ///< score 1 at [rad]
  double openThreshold = 20.0 * 3.14159265358979323846 / 180.0;  ///< door φ [rad]
  double openFullScale = 60.0 * 3.14159265358979323846 / 180.0;  ///< score 1 at [rad]
  double squashThreshold = 0.02;  ///< plate compression [m]
  double squashFullScale = 0.05;  ///< score 1 at [m]

  /// Threshold of `e` in its displacement unit ([rad] or [m]).
  double threshold(ObjectEvent e) const;
  /// Full scale of `e` in its displacement unit ([rad] or [m]).
  double fullScale(ObjectEvent e) const;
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
