#include "shadow_maps/shadow_map_layers.hpp"
#include "sombra/gpu/shadow_map_culling.hpp"

namespace sombra::gpu {

uint32_t efcCubeFaces(const Scene& scene, const Camera& camera, uint32_t width, uint32_t height,
                      const glm::vec4& light, const ShadowMapOptions& options) {
  const LayerCulling culling(scene, ShadowMapKind::Cube, ShadowMapCulling::Frustum);
  // The near plane does not bound the culling's view frustum (it starts at the camera).
  const ViewConstants view = viewConstants(camera, width, height, 1.0f);
  const float offset = options.normalOffset * texelAngle(ShadowMapKind::Cube, 1.0f, options.size);
  return culling.cull(glm::vec3(light) / light.w, basisAlong(glm::vec3(0.0f, -1.0f, 0.0f)), 1.0f, offset, view).activeLayers;
}

}  // namespace sombra::gpu
