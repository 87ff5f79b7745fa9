#include "objects/action_recognition.h"

#include <algorithm>
#include <stdexcept>

namespace causact {

const EventCriterion& ActionRecognitionParams::criterion(ObjectEvent e) const {
  for (const EventCriterion& c : criteria)
    if (c.event == e) return c;
  throw std::invalid_argument("ActionRecognitionParams: no criterion for '" + toString(e) + "'");
}

EventMonitor::EventMonitor(std::optional<ObjectEvent> afforded,
                           const ActionRecognitionParams& params)
    : afforded_(afforded), params_(params) {
  if (afforded_ && (params_.threshold(*afforded_) <= 0 ||
                    params_.fullScale(*afforded_) < params_.threshold(*afforded_)))
    throw std::invalid_argument("EventMonitor: need 0 < threshold <= full scale");
}

void EventMonitor::observe(double time, double displacement) {
  if (hasSample_ && time < lastTime_)
    throw std::invalid_argument("EventMonitor::observe: time went backwards");
  if (afforded_ && timeOfEvent_ < 0) {
    const double threshold = params_.threshold(*afforded_);
    if (displacement >= threshold) {
      // interpolate the crossing between the previous sample and this one
      if (hasSample_ && lastDisplacement_ < threshold && displacement > lastDisplacement_) {
        const double f = (threshold - lastDisplacement_) / (displacement - lastDisplacement_);
        timeOfEvent_ = lastTime_ + f * (time - lastTime_);
      } else {
        timeOfEvent_ = time;
      }
    }
  }
  peak_ = std::max(peak_, displacement);
  hasSample_ = true;
  lastTime_ = time;
  lastDisplacement_ = displacement;
}

EventReport EventMonitor::report() const {
  EventReport r;
  r.peak = peak_;
  if (afforded_ && timeOfEvent_ >= 0) {
    r.event = *afforded_;
    r.score = std::min(1.0, peak_ / params_.fullScale(*afforded_));
    r.timeOfEvent = timeOfEvent_;
  }
  return r;
}

void EventMonitor::reset() {
  hasSample_ = false;
  lastTime_ = lastDisplacement_ = peak_ = 0.0;
  timeOfEvent_ = -1.0;
}

EventReport recognizeEvent(std::optional<ObjectEvent> afforded,
                           const std::vector<DisplacementSample>& samples,
                           const ActionRecognitionParams& params) {
  EventMonitor monitor(afforded, params);
  for (const DisplacementSample& s : samples) monitor.observe(s.time, s.displacement);
  return monitor.report();
}

}  // namespace causact
