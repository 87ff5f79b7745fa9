// Plain 8-bit RGB image, row 0 at the top.
#pragma once

#include <cstdint>
#include <vector>

namespace causact {

/// 8-bit RGB image in row-major order, row 0 at the top.
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< (height x width x 3)
};

}  // namespace causact
