#include "cube_faces_overlay.hpp"

#include <cmath>

#include "projection.hpp"
#include "sombra/gpu/shadow_map_culling.hpp"

namespace sombra::cli::view {

uint32_t cubeFace(const glm::vec3& d) {
  const glm::vec3 m = glm::abs(d);
  const uint32_t axis = m.x >= m.y && m.x >= m.z ? 0 : m.y >= m.z ? 1 : 2;
  return 2 * axis + (d[axis] < 0.0f ? 1 : 0);
}

const char* cubeFaceName(uint32_t face) {
  static constexpr const char* kNames[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  return kNames[face % 6];
}

void drawCubeFaces(Image& image, const GBuffer& gbuffer, const glm::vec4& light) {
  static constexpr Rgb kFaceColours[6] = {{255, 60, 60}, {120, 0, 0}, {60, 255, 60}, {0, 120, 0}, {60, 60, 255}, {0, 0, 120}};
  const glm::vec3 position = glm::vec3(light) / light.w;
  for (size_t i = 0; i < gbuffer.triangle.size(); ++i) {
    if (gbuffer.triangle[i] == GBuffer::kNoHit) continue;
    const Rgb& colour = kFaceColours[cubeFace(gbuffer.position[i] - position)];
    for (int c = 0; c < 3; ++c) {
      uint8_t& value = image.pixels[i * 3 + c];
      value = uint8_t((uint32_t(value) + colour[c] + 1) / 2);
    }
  }
}

std::optional<uint32_t> drawnCubeFaces(const Scene& scene, const Camera& camera, uint32_t width, uint32_t height,
                                       const glm::vec4& light, const gpu::MethodOptions& options) {
  using Culling = gpu::ShadowMapOptions::Culling;
  if (options.shadowMap.cubeCulling == Culling::None) return 0x3Fu;
  if (options.shadowMap.cubeCulling == Culling::Frustum)
    return gpu::efcCubeFaces(scene, camera, width, height, light, options.shadowMap);
  return std::nullopt;
}

}  // namespace sombra::cli::view
