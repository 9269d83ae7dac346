#pragma once
// The vector part of shadeGBuffer() (shading_rows.cpp, Google Highway, dynamic dispatch).
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "sombra/image/gbuffer.hpp"

namespace sombra::shading_kernels {

// linearToSrgb8's table: step[k] the least float the formula encodes as at least k (step[256] =
// +inf), start[b] its value at the first float of bucket b (the floats in [0, 1] sharing bits >> 15).
struct SrgbSteps {
  const float* step;
  const int32_t* start;
};

// One light as the shading takes it: a point at `point` (w != 0, already divided) or a direction.
struct ShadingLight {
  bool directional;
  glm::vec3 vector;
  const uint8_t* mask;
};

// Pixels [first, last) of the image: exactly the values of shadeGBuffer's per-pixel formula.
void shadePixels(const GBuffer& gbuffer, const ShadingLight* lights, size_t lightCount, const float* baseColor,
                 const SrgbSteps& srgb, const uint8_t* background, size_t first, size_t last, uint8_t* rgb);

}  // namespace sombra::shading_kernels
