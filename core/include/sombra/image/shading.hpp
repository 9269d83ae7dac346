#pragma once
// Lambert + ambient shading of a G-buffer under a shadow mask, for looking at results.
#include <vector>

#include <glm/glm.hpp>

#include "sombra/image/gbuffer.hpp"
#include "sombra/image/image.hpp"

namespace sombra {

inline constexpr float kAmbient = 0.15f;
inline constexpr glm::vec3 kBackground{0.02f};  // linear dark grey

// Returns an RGB image, sRGB-encoded, where each surface pixel is
//   base * (kAmbient + (1 - kAmbient) * sum over lights i of mask_i * max(0, n . normalize(towards light i)))
// with base = triangleBaseColor[triangle] (linear), and background pixels are kBackground: the
// lights' direct contributions add up, the ambient term counts once. Each light is homogeneous
// (w != 0 point light at xyz / w, w = 0 direction towards it). masks[i] is light i's, of
// width * height values; masks.size() == lights.size() >= 1; every hit triangle must index
// triangleBaseColor. Throws std::invalid_argument otherwise.
Image shadeGBuffer(const GBuffer& gbuffer, const std::vector<std::vector<uint8_t>>& masks,
                   const std::vector<glm::vec3>& triangleBaseColor, const std::vector<glm::vec4>& lights);
// The same image into `out`, whose storage is reused when its size matches (rows in parallel).
void shadeGBuffer(const GBuffer& gbuffer, const std::vector<const std::vector<uint8_t>*>& masks,
                  const std::vector<glm::vec3>& triangleBaseColor, const std::vector<glm::vec4>& lights, Image& out);
// One light.
inline Image shadeGBuffer(const GBuffer& gbuffer, const std::vector<uint8_t>& mask,
                          const std::vector<glm::vec3>& triangleBaseColor, const glm::vec4& light) {
  return shadeGBuffer(gbuffer, std::vector<std::vector<uint8_t>>{mask}, triangleBaseColor,
                      std::vector<glm::vec4>{light});
}

// Linear [0, 1] (clamped) to an 8-bit sRGB value: linearToSrgb8Formula's value for every float,
// from a table of the floats where it steps up.
uint8_t linearToSrgb8(float linear);
// The defining formula: the sRGB curve of the clamped value, times 255, rounded to nearest.
uint8_t linearToSrgb8Formula(float linear);

}  // namespace sombra
