// Locations files: what locationsCsv writes, readLocationsCsv reads back exactly, so a
// model directory's locations.csv gives the same trials as the locations it was made with.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "studies/cli_errors.h"
#include "studies/locations.h"

namespace causact {
namespace {

TEST(Locations, CsvRoundTripIsExact) {
  std::vector<NamedLocation> all = defaultLocations();
  all.push_back({{"odd", 0.1 + 0.2 + 0.0612345678901234, -1.0 / 7.0}, "validation"});
  const std::filesystem::path p = std::filesystem::temp_directory_path() /
                                  ("causact_locations_test_" + std::to_string(getpid()) + ".csv");
  std::ofstream(p) << locationsCsv(all);
  const std::vector<NamedLocation> back = readLocationsCsv(p.string());
  std::filesystem::remove(p);
  ASSERT_EQ(back.size(), all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(back[i].at.name, all[i].at.name);
    EXPECT_EQ(back[i].at.x, all[i].at.x) << all[i].at.name;  // bit for bit
    EXPECT_EQ(back[i].at.y, all[i].at.y) << all[i].at.name;
    EXPECT_EQ(back[i].set, all[i].set);
  }
  std::filesystem::remove(p);
}

TEST(Locations, JitteredPlacementsMustStayInTheReachableRegion) {
  const TableWorkspace ws;
  const double j = 0.01;
  // the built-in seen locations keep the default jitter inside
  EXPECT_NO_THROW(requireJitteredPlacementsInside(
      locationsInSet(defaultLocations(), "seen"), j, "simple.placement_jitter_m"));
  // 5 mm inside the inner arc, straight ahead: the square's near edge crosses the arc
  const learning::Location nearEdge{"near", ws.minRadius + 0.005, 0.0};
  EXPECT_THROW(requireJitteredPlacementsInside({nearEdge}, j, "k"), BadInput);
  EXPECT_NO_THROW(requireJitteredPlacementsInside({nearEdge}, 0.004, "k"));
  EXPECT_NO_THROW(requireJitteredPlacementsInside({nearEdge}, 0.0, "k"));
  // 5 mm inside the outer arc: a far corner leaves it
  const learning::Location farEdge{"far", ws.maxRadius - 0.005, 0.0};
  EXPECT_THROW(requireJitteredPlacementsInside({farEdge}, j, "k"), BadInput);
  // the message names the location and the key
  try {
    requireJitteredPlacementsInside({nearEdge}, j, "causative.placement_jitter_m");
    FAIL() << "no throw";
  } catch (const BadInput& e) {
    EXPECT_NE(std::string(e.what()).find("'near'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("causative.placement_jitter_m"), std::string::npos);
  }
}

}  // namespace
}  // namespace causact

namespace causact {
namespace {

// A set name a letter or two from "seen" is warned about (its locations would not be trained
// at); "seen", "unseen", and names far from "seen" are not; each such set is named once.
TEST(Locations, SetNamesNearSeenAreWarnedAbout) {
  auto at = [](const std::string& name, const std::string& set) {
    return NamedLocation{{name, 0.35, 0.0}, set};
  };
  EXPECT_TRUE(likelySetNameTypos({at("a", "seen"), at("b", "unseen"), at("c", "validation"),
                                  at("d", "far"), at("e", "test")})
                  .empty());
  const auto w = likelySetNameTypos(
      {at("a", "seen"), at("b", "sene"), at("c", "sene"), at("d", "Seen"), at("e", "seed")});
  ASSERT_EQ(w.size(), 3u);
  EXPECT_NE(w[0].find("set 'sene' (location 'b')"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("'Seen'"), std::string::npos) << w[1];
  EXPECT_NE(w[2].find("'seed'"), std::string::npos) << w[2];
}

}  // namespace
}  // namespace causact
