#include <gtest/gtest.h>

#include "objects/object_event.h"

namespace causact {
namespace {

TEST(ObjectEventTest, NamesRoundTrip) {
  for (ObjectEvent e : {ObjectEvent::Bend, ObjectEvent::Open, ObjectEvent::Squash}) {
    const auto parsed = parseObjectEvent(toString(e));
    ASSERT_TRUE(parsed.has_value());
    EXPECT_EQ(*parsed, e);
  }
  EXPECT_EQ(toString(ObjectEvent::Squash), "squash");
}

TEST(ObjectEventTest, UnknownNamesAreRejected) {
  EXPECT_FALSE(parseObjectEvent("").has_value());
  EXPECT_FALSE(parseObjectEvent("Bend").has_value());
  EXPECT_FALSE(parseObjectEvent("touch").has_value());
}

}  // namespace
}  // namespace causact
