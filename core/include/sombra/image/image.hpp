#pragma once
// 8-bit images as the commands write them, and their PNG files.
#include <cstdint>
#include <string>
#include <vector>

namespace sombra {

struct Image {
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t channels = 0;        // 1 grey, 3 RGB
  std::vector<uint8_t> pixels;  // row-major, top row first, channels interleaved

  Image() = default;
  Image(uint32_t width, uint32_t height, uint32_t channels)
      : width(width), height(height), channels(channels), pixels(size_t(width) * height * channels) {}
};

// `mask` holds width * height values 0 or 1 (shadow masks: 1 lit); returns grey 0 / 255.
Image maskImage(uint32_t width, uint32_t height, const std::vector<uint8_t>& mask);

// Writes `image` (1 or 3 channels, pixels.size() = width * height * channels) as a PNG file.
// Throws InputError(path, ...) when the file cannot be written, std::invalid_argument when the
// image is not of that shape.
void writePng(const std::string& path, const Image& image);

}  // namespace sombra
