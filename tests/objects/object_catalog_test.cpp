#include <gtest/gtest.h>

#include <set>

#include "objects/object_catalog.h"

namespace causact {
namespace {

TEST(ObjectCatalogTest, NamesRoundTrip) {
  const std::vector<std::string> names = objectNames();
  EXPECT_EQ(names, (std::vector<std::string>{"cylinder", "lever", "door", "plates"}));
  std::set<ObjectEvent> events;
  for (const std::string& n : names) {
    const auto object = makeObject(n);
    ASSERT_NE(object, nullptr);
    EXPECT_EQ(object->name(), n);
    const ObjectDescription d = describeObject(n);
    EXPECT_EQ(d.name, n);
    EXPECT_EQ(d.event, object->affordedEvent());
    EXPECT_FALSE(d.parameters.empty());
    if (object->affordedEvent()) events.insert(*object->affordedEvent());
  }
  EXPECT_FALSE(makeObject("cylinder")->affordedEvent().has_value());
  EXPECT_EQ(events.size(), 3u);  // bend, open, squash, one each
}

TEST(ObjectCatalogTest, DescriptionsCarrySpringConstants) {
  for (const char* n : {"lever", "door", "plates"}) {
    bool found = false;
    for (const ObjectParameter& p : describeObject(n).parameters)
      if (p.key == "stiffness") found = p.value > 0 && !p.unit.empty();
    EXPECT_TRUE(found) << n;
  }
}

TEST(ObjectCatalogTest, UnknownNameThrowsNamingIt) {
  for (auto f : {+[](const std::string& n) { makeObject(n); },
                 +[](const std::string& n) { describeObject(n); }}) {
    try {
      f("teapot");
      FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("teapot"), std::string::npos) << what;
      EXPECT_NE(what.find("lever"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace causact
