// PNG round trip and error reporting.
#include "biomech/retina/png_writer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>

namespace causact {
namespace {

TEST(PngWriter, RoundTripGivesIdenticalPixels) {
  RgbImage img;
  img.width = 37;  // odd sizes exercise row strides
  img.height = 23;
  img.rgb.resize(std::size_t(img.width) * img.height * 3);
  std::mt19937 rng(7);
  for (auto& b : img.rgb) b = static_cast<std::uint8_t>(rng() & 0xFF);
  const std::string path = ::testing::TempDir() + "retina_png_round_trip.png";
  writePng(path, img);
  const RgbImage back = readPng(path);
  EXPECT_EQ(back.width, img.width);
  EXPECT_EQ(back.height, img.height);
  EXPECT_EQ(back.rgb, img.rgb);
  std::remove(path.c_str());
}

TEST(PngWriter, UnwritablePathThrowsNamingThePath) {
  RgbImage img;
  img.width = 2;
  img.height = 2;
  img.rgb.assign(12, 100);
  const std::string path = "/nonexistent-dir-causact/sub/out.png";
  try {
    writePng(path, img);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(PngWriter, MalformedImageThrows) {
  RgbImage img;
  img.width = 4;
  img.height = 4;
  img.rgb.assign(10, 0);  // too short
  EXPECT_THROW(writePng(::testing::TempDir() + "retina_bad.png", img), std::runtime_error);
}

TEST(PngWriter, MissingFileThrowsOnRead) {
  EXPECT_THROW(readPng("/nonexistent-dir-causact/none.png"), std::runtime_error);
}

}  // namespace
}  // namespace causact
