#include "sombra/image/shading.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

namespace sombra {

uint8_t linearToSrgb8(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  const float srgb = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  return uint8_t(std::lround(srgb * 255.0f));
}

Image shadeGBuffer(const GBuffer& gbuffer, const std::vector<std::vector<uint8_t>>& masks,
                   const std::vector<glm::vec3>& triangleBaseColor, const std::vector<glm::vec4>& lights) {
  const size_t n = size_t(gbuffer.width) * gbuffer.height;
  if (lights.empty() || masks.size() != lights.size())
    throw std::invalid_argument(fmt::format("shadeGBuffer: {} masks for {} lights", masks.size(), lights.size()));
  for (const std::vector<uint8_t>& mask : masks)
    if (mask.size() != n || gbuffer.triangle.size() != n || gbuffer.position.size() != n ||
        gbuffer.normal.size() != n)
      throw std::invalid_argument(fmt::format("shadeGBuffer: {}x{} G-buffer with {} triangles, {} mask values",
                                              gbuffer.width, gbuffer.height, gbuffer.triangle.size(),
                                              mask.size()));
  Image image(gbuffer.width, gbuffer.height, 3);
  for (size_t i = 0; i < n; ++i) {
    glm::vec3 color = kBackground;
    const uint32_t triangle = gbuffer.triangle[i];
    if (triangle != GBuffer::kNoHit) {
      if (triangle >= triangleBaseColor.size())
        throw std::invalid_argument(fmt::format("shadeGBuffer: triangle {} has no base colour ({} given)",
                                                triangle, triangleBaseColor.size()));
      float direct = 0.0f;
      for (size_t l = 0; l < lights.size(); ++l) {
        if (!masks[l][i]) continue;
        const glm::vec4& light = lights[l];
        const glm::vec3 towardsLight =
            light.w != 0.0f ? glm::vec3(light) / light.w - gbuffer.position[i] : glm::vec3(light);
        const float length = glm::length(towardsLight);
        const float cosine = length > 0.0f ? glm::dot(gbuffer.normal[i], towardsLight) / length : 0.0f;
        direct += std::max(0.0f, cosine);
      }
      color = triangleBaseColor[triangle] * (kAmbient + (1.0f - kAmbient) * direct);
    }
    for (int c = 0; c < 3; ++c) image.pixels[3 * i + c] = linearToSrgb8(color[c]);
  }
  return image;
}

}  // namespace sombra
