// The stages' names: one to-string and one from-string, inverse of each other.
#include "learning/stage.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

namespace causact::learning {
namespace {

TEST(Stage, NamesRoundTripAndAreDistinct) {
  std::set<std::string> names;
  for (Stage s : kStages) {
    names.insert(toString(s));
    ASSERT_TRUE(parseStage(toString(s)).has_value()) << toString(s);
    EXPECT_EQ(*parseStage(toString(s)), s);
  }
  EXPECT_EQ(names, (std::set<std::string>{"reach", "simple", "causative"}));
}

TEST(Stage, UnknownNamesAreRefused) {
  for (const char* text : {"", "Reach", "grasping", "reach ", "simple,causative"})
    EXPECT_FALSE(parseStage(text).has_value()) << "'" << text << "'";
}

TEST(Stage, OnlyTheLaterStagesReadOnlyTheReachNetwork) {
  EXPECT_FALSE(readsOnlyTheReachNetwork(Stage::Reach));
  EXPECT_TRUE(readsOnlyTheReachNetwork(Stage::Simple));
  EXPECT_TRUE(readsOnlyTheReachNetwork(Stage::Causative));
}

}  // namespace
}  // namespace causact::learning
