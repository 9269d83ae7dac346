#include "sombra/image/mask_metrics.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/core.h>

namespace sombra {
namespace {

void checkMasks(uint32_t width, uint32_t height, const std::vector<uint8_t>& reference,
                const std::vector<uint8_t>& other) {
  const size_t n = size_t(width) * height;
  if (reference.size() != n || other.size() != n)
    throw std::invalid_argument(fmt::format("mask comparison: {}x{} needs {} values, got {} and {}", width,
                                            height, n, reference.size(), other.size()));
}

// True when the clipped 3x3 window around (x, y) holds both values of the reference.
bool nearBoundary(uint32_t width, uint32_t height, const std::vector<uint8_t>& reference, uint32_t x,
                  uint32_t y) {
  const uint8_t centre = reference[size_t(y) * width + x];
  const uint32_t x0 = x > 0 ? x - 1 : 0, x1 = std::min(x + 1, width - 1);
  const uint32_t y0 = y > 0 ? y - 1 : 0, y1 = std::min(y + 1, height - 1);
  for (uint32_t j = y0; j <= y1; ++j)
    for (uint32_t i = x0; i <= x1; ++i)
      if (reference[size_t(j) * width + i] != centre) return true;
  return false;
}

}  // namespace

MaskComparison compareMasks(uint32_t width, uint32_t height, const std::vector<uint8_t>& reference,
                            const std::vector<uint8_t>& other) {
  checkMasks(width, height, reference, other);
  MaskComparison result;
  result.pixels = reference.size();
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      const size_t i = size_t(y) * width + x;
      if (reference[i] == other[i]) continue;
      ++result.differing;
      if (reference[i] == 0) ++result.missingShadow;
      else ++result.extraShadow;
      if (nearBoundary(width, height, reference, x, y)) ++result.differingNearBoundary;
    }
  }
  return result;
}

Image maskDifferenceImage(uint32_t width, uint32_t height, const std::vector<uint8_t>& reference,
                          const std::vector<uint8_t>& other) {
  checkMasks(width, height, reference, other);
  Image image(width, height, 3);
  for (size_t i = 0; i < reference.size(); ++i) {
    uint8_t* rgb = &image.pixels[3 * i];
    if (reference[i] == other[i]) {
      rgb[0] = rgb[1] = rgb[2] = reference[i] ? 192 : 64;
    } else {
      rgb[0] = reference[i] == 0 ? 255 : 0;
      rgb[1] = reference[i] == 0 ? 0 : 255;
      rgb[2] = 0;
    }
  }
  return image;
}

uint64_t maskChecksum(const std::vector<uint8_t>& mask) {
  uint64_t hash = 0xcbf29ce484222325ull;
  for (uint8_t value : mask) {
    hash ^= value;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

}  // namespace sombra
