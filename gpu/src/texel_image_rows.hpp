#pragma once
// The rows of a 2D storage image that holds a table of 16-byte texels (rgba32ui), as dpsv's node
// image and the light grid's triangle image do.
#include <algorithm>
#include <cstdint>

namespace sombra::gpu {

constexpr uint64_t kTexelImageTexelBytes = 16;

// The rows of an image `width` texels wide for `texels` texels: at least one, and a multiple of 4,
// since lavapipe allocates a 2D image's rows so (6 rows took the memory of 8): memory estimates
// from these rows are then what it allocates.
inline uint64_t texelImageRows(uint64_t texels, uint64_t width) {
  constexpr uint64_t kRowAlignment = 4;
  const uint64_t rows = (std::max<uint64_t>(texels, 1) + width - 1) / width;
  return (rows + kRowAlignment - 1) / kRowAlignment * kRowAlignment;
}

// The bytes of that image.
inline uint64_t texelImageBytes(uint64_t texels, uint64_t width) {
  return kTexelImageTexelBytes * width * texelImageRows(texels, width);
}

}  // namespace sombra::gpu
