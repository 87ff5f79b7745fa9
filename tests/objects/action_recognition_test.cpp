// The action-recognition module on synthetic displacement series.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "objects/action_recognition.h"
#include "objects/object_catalog.h"

namespace causact {
namespace {

/// d(t) = amplitude·sin(π t / T) for t ∈ [0, T], sampled every dt.
std::vector<DisplacementSample> makeBump(double amplitude, double T, double dt) {
  std::vector<DisplacementSample> s;
  for (double t = 0; t <= T + 1e-12; t += dt) s.push_back({t, amplitude * std::sin(M_PI * t / T)});
  return s;
}

TEST(ActionRecognitionTest, ThresholdsAreDocumentedValues) {
  const ActionRecognitionParams p;
  EXPECT_NEAR(p.threshold(ObjectEvent::Bend), 15.0 * M_PI / 180, 1e-12);
  EXPECT_NEAR(p.threshold(ObjectEvent::Open), 20.0 * M_PI / 180, 1e-12);
  EXPECT_NEAR(p.threshold(ObjectEvent::Squash), 0.02, 1e-12);
  for (ObjectEvent e : {ObjectEvent::Bend, ObjectEvent::Open, ObjectEvent::Squash})
    EXPECT_GT(p.fullScale(e), p.threshold(e));
}

// The table holds one row per event, each naming the object that affords that event.
TEST(ActionRecognitionTest, TableHasOneRowPerEventOnItsObject) {
  const ActionRecognitionParams p;
  std::set<ObjectEvent> events;
  for (const EventCriterion& c : p.criteria) {
    events.insert(c.event);
    EXPECT_EQ(&p.criterion(c.event), &c);
    const auto object = makeObject(c.object);
    ASSERT_TRUE(object->affordedEvent().has_value()) << c.object;
    EXPECT_EQ(*object->affordedEvent(), c.event) << c.object;
    EXPECT_EQ(c.unit, c.event == ObjectEvent::Squash ? "m" : "rad") << c.object;
  }
  EXPECT_EQ(events.size(), 3u);
  ActionRecognitionParams missing;
  missing.criteria[2].event = ObjectEvent::Open;  // no squash row left
  EXPECT_THROW(missing.threshold(ObjectEvent::Squash), std::invalid_argument);
  EXPECT_THROW((void)EventMonitor(ObjectEvent::Squash, missing), std::invalid_argument);
}

TEST(ActionRecognitionTest, AboveThresholdIsTheAffordedEvent) {
  const ActionRecognitionParams p;
  for (ObjectEvent e : {ObjectEvent::Bend, ObjectEvent::Open, ObjectEvent::Squash}) {
    const double amplitude = 1.5 * p.threshold(e);
    const EventReport r = recognizeEvent(e, makeBump(amplitude, 1.0, 0.001), p);
    ASSERT_TRUE(r.event.has_value());
    EXPECT_EQ(*r.event, e);
    EXPECT_NEAR(r.peak, amplitude, 1e-9);
    EXPECT_NEAR(r.score, amplitude / p.fullScale(e), 1e-9);
    // first crossing of sin(π t) = 1/1.5
    EXPECT_NEAR(r.timeOfEvent, std::asin(1.0 / 1.5) / M_PI, 1e-4);
  }
}

TEST(ActionRecognitionTest, ScoreSaturatesAtFullScale) {
  const ActionRecognitionParams p;
  const EventReport r =
      recognizeEvent(ObjectEvent::Squash, makeBump(3 * p.fullScale(ObjectEvent::Squash), 1.0, 0.01), p);
  ASSERT_TRUE(r.event.has_value());
  EXPECT_EQ(r.score, 1.0);
}

TEST(ActionRecognitionTest, LightTouchAndRestAreNoEvent) {
  const ActionRecognitionParams p;
  // a couple of degrees / millimetres
  EXPECT_FALSE(recognizeEvent(ObjectEvent::Bend, makeBump(2.0 * M_PI / 180, 1, 0.01), p).event);
  EXPECT_FALSE(recognizeEvent(ObjectEvent::Open, makeBump(3.0 * M_PI / 180, 1, 0.01), p).event);
  const EventReport r = recognizeEvent(ObjectEvent::Squash, makeBump(0.002, 1, 0.01), p);
  EXPECT_FALSE(r.event.has_value());
  EXPECT_EQ(r.score, 0.0);
  EXPECT_NEAR(r.peak, 0.002, 1e-12);
  EXPECT_LT(r.timeOfEvent, 0.0);
  EXPECT_FALSE(recognizeEvent(ObjectEvent::Bend, makeBump(0.0, 1, 0.01), p).event);
  EXPECT_FALSE(recognizeEvent(ObjectEvent::Bend, {}, p).event);
}

TEST(ActionRecognitionTest, NegativeDisplacementIsNotTheEvent) {
  // plates lifted or a door pulled against its stop move away from the event
  const EventReport r = recognizeEvent(ObjectEvent::Squash, makeBump(-0.05, 1, 0.01));
  EXPECT_FALSE(r.event.has_value());
  EXPECT_LT(r.peak, 1e-12);  // only sin(π)'s rounding is above 0
}

TEST(ActionRecognitionTest, CylinderNeverReportsAnEvent) {
  const EventReport r = recognizeEvent(std::nullopt, makeBump(1.0, 1, 0.01));
  EXPECT_FALSE(r.event.has_value());
  EXPECT_EQ(r.score, 0.0);
}

TEST(ActionRecognitionTest, MonitorStreamsLikeTheBatchAndResets) {
  const auto samples = makeBump(0.04, 1.0, 0.01);
  EventMonitor monitor(ObjectEvent::Squash);
  for (const auto& s : samples) monitor.observe(s.time, s.displacement);
  const EventReport streamed = monitor.report();
  const EventReport batch = recognizeEvent(ObjectEvent::Squash, samples);
  EXPECT_EQ(streamed.event, batch.event);
  EXPECT_EQ(streamed.score, batch.score);
  EXPECT_EQ(streamed.timeOfEvent, batch.timeOfEvent);
  EXPECT_THROW(monitor.observe(0.5, 0.0), std::invalid_argument);
  monitor.reset();
  EXPECT_FALSE(monitor.report().event.has_value());
  EXPECT_EQ(monitor.report().peak, 0.0);
}

}  // namespace
}  // namespace causact
