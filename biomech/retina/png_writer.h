// PNG files for RgbImage (libpng).
#pragma once

#include <string>

#include "biomech/retina/image.h"

namespace causact {

/// Writes an 8-bit RGB PNG.
/// @throws std::runtime_error naming `path` if the image is malformed or the file cannot be written.
void writePng(const std::string& path, const RgbImage& image);

/// Reads any PNG, converted to 8-bit RGB (alpha dropped, composited on black).
/// @throws std::runtime_error naming `path` if the file cannot be read or decoded.
RgbImage readPng(const std::string& path);

}  // namespace causact
