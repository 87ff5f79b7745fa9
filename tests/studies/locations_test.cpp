// Locations files: what locationsCsv writes, readLocationsCsv reads back exactly, so a
// model directory's locations.csv gives the same trials as the locations it was made with.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "studies/locations.h"

namespace causact {
namespace {

TEST(Locations, CsvRoundTripIsExact) {
  std::vector<NamedLocation> all = defaultLocations();
  all.push_back({{"odd", 0.1 + 0.2 + 0.0612345678901234, -1.0 / 7.0}, "validation"});
  const std::filesystem::path p = std::filesystem::temp_directory_path() / "causact_locations_test.csv";
  std::ofstream(p) << locationsCsv(all);
  const std::vector<NamedLocation> back = readLocationsCsv(p.string());
  ASSERT_EQ(back.size(), all.size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(back[i].at.name, all[i].at.name);
    EXPECT_EQ(back[i].at.x, all[i].at.x) << all[i].at.name;  // bit for bit
    EXPECT_EQ(back[i].at.y, all[i].at.y) << all[i].at.name;
    EXPECT_EQ(back[i].set, all[i].set);
  }
  std::filesystem::remove(p);
}

}  // namespace
}  // namespace causact
