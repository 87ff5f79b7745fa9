#include "biomech/retina/png_writer.h"

#include <png.h>

#include <cstring>
#include <stdexcept>

namespace causact {

void writePng(const std::string& path, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw std::runtime_error("writePng: malformed image for '" + path + "'");
  }
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(), image.width * 3, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error("writePng: cannot write '" + path + "': " + why);
  }
}

RgbImage readPng(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    throw std::runtime_error("readPng: cannot read '" + path + "': " + png.message);
  }
  png.format = PNG_FORMAT_RGB;
  RgbImage out;
  out.width = static_cast<int>(png.width);
  out.height = static_cast<int>(png.height);
  out.rgb.resize(PNG_IMAGE_SIZE(png));
  png_color black{0, 0, 0};
  if (!png_image_finish_read(&png, &black, out.rgb.data(), out.width * 3, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error("readPng: cannot decode '" + path + "': " + why);
  }
  return out;
}

}  // namespace causact
