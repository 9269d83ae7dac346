#pragma once
// The vector part of shadeGBuffer() (shading_rows.cpp, Google Highway, dynamic dispatch).
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "sombra/image/gbuffer.hpp"

namespace sombra::shading_kernels {

// linearToSrgb8 by buckets of floats (the floats in [0, 1] sharing bits >> 15, bucket
// firstBucket + b at bucket[b]): bucket[b] >> 16 is the formula's value at the bucket's first float
// and bucket[b] & 0xffff the low 15 bits of the one float in the bucket where it steps up by one,
// 0x8000 where it does not (it never steps twice in a bucket). Bucket firstBucket and the floats
// below it encode as 0.
struct SrgbBuckets {
  const uint32_t* bucket;
  uint32_t firstBucket;
};

// One light as the shading takes it: a point at `point` (w != 0, already divided) or a direction.
struct ShadingLight {
  bool directional;
  glm::vec3 vector;
  const uint8_t* mask;
};

// Pixels [first, last) of the image: exactly the values of shadeGBuffer's per-pixel formula.
// baseColor holds colorCount colours (3 floats each, at least one); returns the first pixel of
// the range whose triangle has none, `last` when every one has (such a pixel's bytes are not the
// formula's).
size_t shadePixels(const GBuffer& gbuffer, const ShadingLight* lights, size_t lightCount, const float* baseColor,
                   size_t colorCount, const SrgbBuckets& srgb, const uint8_t* background, size_t first, size_t last,
                   uint8_t* rgb);

}  // namespace sombra::shading_kernels
