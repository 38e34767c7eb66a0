#pragma once
// An 8-bit RGB image, rows top to bottom, and PNG writing (zlib) and reading (stb).

#include <cstdint>
#include <filesystem>
#include <vector>

namespace auvsim {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, first row = top of the picture

  const std::uint8_t* Pixel(int x, int y) const { return &rgb[3 * (y * width + x)]; }
};

// Throws std::runtime_error naming the file on failure.
void WritePng(const Image& image, const std::filesystem::path& file);
// Any PNG, converted to RGB. Throws std::runtime_error naming the file on failure.
Image ReadPng(const std::filesystem::path& file);

}  // namespace auvsim
