#include <zlib.h>

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/image.h"

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb_image.h>

namespace auvsim {
namespace {

// Frames are deflated by zlib itself, every row with PNG's "sub" filter (each byte minus the
// same channel one pixel to the left). On rendered 640x480 frames zlib at level 2 took about
// a quarter of stb_image_write's time at its level 4 with the same filter (5.7 vs 25.9 ms a
// frame under one load) for as large files (65 vs 67 kB); levels 1-3 cost about the same, 6
// three times as much for 48 kB.
constexpr int kDeflateLevel = 2;
constexpr std::uint8_t kSubFilter = 1;

void AppendBigEndian(std::string* out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8) out->push_back(static_cast<char>(value >> shift));
}

// A chunk: length, type, data, CRC-32 of type and data.
void AppendChunk(std::string* png, const char (&type)[5], const std::uint8_t* data, size_t size) {
  AppendBigEndian(png, static_cast<std::uint32_t>(size));
  const size_t start = png->size();
  png->append(type, 4);
  png->append(reinterpret_cast<const char*>(data), size);
  AppendBigEndian(png, static_cast<std::uint32_t>(crc32(
                           0, reinterpret_cast<const Bytef*>(png->data() + start), 4 + size)));
}

std::string EncodePng(const Image& image) {
  const size_t stride = 3 * static_cast<size_t>(image.width);
  std::vector<std::uint8_t> filtered((stride + 1) * image.height);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* in = image.rgb.data() + y * stride;
    std::uint8_t* out = filtered.data() + y * (stride + 1);
    out[0] = kSubFilter;
    for (size_t i = 0; i < stride; ++i) out[1 + i] = in[i] - (i >= 3 ? in[i - 3] : 0);
  }
  uLongf deflated_size = compressBound(filtered.size());
  std::vector<std::uint8_t> deflated(deflated_size);
  if (compress2(deflated.data(), &deflated_size, filtered.data(), filtered.size(), kDeflateLevel) !=
      Z_OK) {
    throw std::runtime_error("deflate failed");
  }
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string header;
  AppendBigEndian(&header, image.width);
  AppendBigEndian(&header, image.height);
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, filters, no interlace
  AppendChunk(&png, "IHDR", reinterpret_cast<const std::uint8_t*>(header.data()), header.size());
  AppendChunk(&png, "IDAT", deflated.data(), deflated_size);
  AppendChunk(&png, "IEND", nullptr, 0);
  return png;
}

}  // namespace

void WritePng(const Image& image, const std::filesystem::path& file) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != 3 * static_cast<size_t>(image.width) * image.height) {
    throw std::runtime_error(file.string() + ": cannot write PNG of a " +
                             std::to_string(image.width) + "x" + std::to_string(image.height) +
                             " image with " + std::to_string(image.rgb.size()) + " bytes");
  }
  std::string png;
  try {
    png = EncodePng(image);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(file.string() + ": cannot write PNG (" + e.what() + ")");
  }
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(png.data(), static_cast<std::streamsize>(png.size()));
  out.close();
  if (!out) throw std::runtime_error(file.string() + ": cannot write PNG");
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
