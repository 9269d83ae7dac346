// PNG files: what is written reads back byte for byte; unwritable paths are input errors.
#include "sombra/image/image.hpp"

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>

#include <gtest/gtest.h>

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include "sombra/util/error.hpp"

namespace sombra {
namespace {

std::filesystem::path scratchDir() {
  const auto dir = std::filesystem::temp_directory_path() / "sombra_png_test";
  std::filesystem::create_directories(dir);
  return dir;
}

Image randomImage(uint32_t width, uint32_t height, uint32_t channels, uint32_t seed) {
  Image image(width, height, channels);
  std::mt19937 random(seed);
  for (uint8_t& value : image.pixels) value = uint8_t(random() & 0xff);
  return image;
}

Image readBack(const std::string& path, int channels) {
  int w = 0, h = 0, c = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &c, channels);
  EXPECT_NE(data, nullptr) << path << ": " << stbi_failure_reason();
  if (!data) return {};
  EXPECT_EQ(c, channels);
  Image image{uint32_t(w), uint32_t(h), uint32_t(channels)};
  image.pixels.assign(data, data + size_t(w) * h * channels);
  stbi_image_free(data);
  return image;
}

TEST(Png, GreyAndRgbRoundTripExactly) {
  for (const uint32_t channels : {1u, 3u}) {
    const Image written = randomImage(37, 23, channels, 7u + channels);
    const std::string path = (scratchDir() / ("round_trip_" + std::to_string(channels) + ".png")).string();
    writePng(path, written);
    const Image read = readBack(path, int(channels));
    EXPECT_EQ(read.width, written.width);
    EXPECT_EQ(read.height, written.height);
    EXPECT_EQ(read.pixels, written.pixels) << "channels " << channels;
  }
}

TEST(Png, MaskImageIsBlackAndWhite) {
  const std::vector<uint8_t> mask = {1, 0, 0, 1, 1, 0};
  const Image image = maskImage(3, 2, mask);
  EXPECT_EQ(image.channels, 1u);
  EXPECT_EQ(image.pixels, (std::vector<uint8_t>{255, 0, 0, 255, 255, 0}));
  const std::string path = (scratchDir() / "mask.png").string();
  writePng(path, image);
  EXPECT_EQ(readBack(path, 1).pixels, image.pixels);
  EXPECT_THROW(maskImage(4, 2, mask), std::invalid_argument);
}

TEST(Png, UnwritablePathIsAnInputErrorNamingIt) {
  const std::string path = (scratchDir() / "no_such_dir" / "x.png").string();
  try {
    writePng(path, randomImage(4, 4, 3, 1u));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path);
  }
}

TEST(Png, MalformedImagesAreRejected) {
  Image wrongSize(4, 4, 3);
  wrongSize.pixels.pop_back();
  EXPECT_THROW(writePng((scratchDir() / "bad.png").string(), wrongSize), std::invalid_argument);
  EXPECT_THROW(writePng((scratchDir() / "bad.png").string(), Image(4, 4, 2)), std::invalid_argument);
}

}  // namespace
}  // namespace sombra
