#include "methods/cube/cube_method.hpp"

#include "shadow_maps/shadow_map_method.hpp"

namespace sombra::gpu {

std::unique_ptr<ShadowMethod> createCubeMethod(const MethodSetup& setup) {
  const std::string& c = setup.options.cubeCulling;
  const ShadowMapCulling culling = c == "none"      ? ShadowMapCulling::None
                                   : c == "objects" ? ShadowMapCulling::Objects
                                                    : ShadowMapCulling::Frustum;
  return createShadowMapMethod(setup, ShadowMapKind::Cube, culling);
}

}  // namespace sombra::gpu
