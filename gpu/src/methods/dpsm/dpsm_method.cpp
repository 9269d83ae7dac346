#include "methods/dpsm/dpsm_method.hpp"

#include "shadow_maps/shadow_map_method.hpp"

namespace sombra::gpu {

std::unique_ptr<ShadowMethod> createDpsmMethod(const MethodSetup& setup) {
  return createShadowMapMethod(setup, ShadowMapKind::Paraboloid, setup.options.shadowMap.paraboloidCulling);
}

}  // namespace sombra::gpu
