#include "methods/cube/cube_method.hpp"

#include "shadow_maps/shadow_map_method.hpp"

namespace sombra::gpu {

std::unique_ptr<ShadowMethod> createCubeMethod(const MethodSetup& setup) {
  return createShadowMapMethod(setup, ShadowMapKind::Cube, setup.options.shadowMap.cubeCulling);
}

}  // namespace sombra::gpu
