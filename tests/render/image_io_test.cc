// PNG writing (zlib, sub-filtered rows) against an independent reader (stb): every pixel comes
// back, whatever the width, and unusable images or files are clear errors.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "render/image.h"
#include "tests/support/run_fixture.h"

namespace auvsim {
namespace {

using ::testing::HasSubstr;

Image NoiseImage(int width, int height, unsigned seed) {
  std::mt19937 generator(seed);
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.resize(3 * static_cast<size_t>(width) * height);
  for (std::uint8_t& byte : image.rgb) byte = static_cast<std::uint8_t>(generator() & 0xff);
  return image;
}

TEST(ImageIo, WrittenPngReadsBackPixelForPixel) {
  const auto dir = testing::FreshTestDir();
  for (const auto& [width, height] : {std::pair{1, 1}, std::pair{7, 3}, std::pair{640, 480}}) {
    const Image written = NoiseImage(width, height, static_cast<unsigned>(width));
    const auto file = dir / ("noise_" + std::to_string(width) + ".png");
    WritePng(written, file);
    const Image read = ReadPng(file);
    EXPECT_EQ(read.width, width);
    EXPECT_EQ(read.height, height);
    EXPECT_EQ(read.rgb, written.rgb) << width << "x" << height;
  }
}

TEST(ImageIo, UnusableImageOrFileIsAClearError) {
  const auto dir = testing::FreshTestDir();
  Image short_of_bytes = NoiseImage(4, 4, 1);
  short_of_bytes.rgb.pop_back();
  EXPECT_THAT(
      [&] { WritePng(short_of_bytes, dir / "short.png"); },
      ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("short.png: cannot write PNG")));
  EXPECT_THAT(
      [&] { WritePng(NoiseImage(4, 4, 2), dir / "missing" / "frame.png"); },
      ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("frame.png: cannot write PNG")));
}

}  // namespace
}  // namespace auvsim
