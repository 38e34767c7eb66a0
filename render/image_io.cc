#include <stdexcept>
#include <string>

#include "render/image.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb_image_write.h>
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb_image.h>

namespace auvsim {
namespace {

// stb tries all five PNG row filters per row by default; the "sub" filter alone with zlib
// level 4 measured 2.5x faster on rendered frames and the files came out 3% smaller. Set once
// before any thread writes (these globals are private to this file: STB_IMAGE_WRITE_STATIC).
[[maybe_unused]] const bool kPngSettingsApplied = [] {
  stbi_write_force_png_filter = 1;
  stbi_write_png_compression_level = 4;
  return true;
}();

}  // namespace

void WritePng(const Image& image, const std::filesystem::path& file) {
  if (!stbi_write_png(file.c_str(), image.width, image.height, 3, image.rgb.data(),
                      3 * image.width)) {
    throw std::runtime_error(file.string() + ": cannot write PNG");
  }
}

Image ReadPng(const std::filesystem::path& file) {
  int width = 0, height = 0, channels = 0;
  unsigned char* data = stbi_load(file.c_str(), &width, &height, &channels, 3);
  if (!data) {
    throw std::runtime_error(file.string() + ": cannot decode PNG (" + stbi_failure_reason() + ")");
  }
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.assign(data, data + static_cast<size_t>(width) * height * 3);
  stbi_image_free(data);
  return image;
}

}  // namespace auvsim
