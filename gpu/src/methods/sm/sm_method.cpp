#include "methods/sm/sm_method.hpp"

#include "shadow_maps/shadow_map_method.hpp"

namespace sombra::gpu {

std::unique_ptr<ShadowMethod> createSmMethod(const MethodSetup& setup) {
  return createShadowMapMethod(setup, ShadowMapKind::Spot, ShadowMapCulling::None);
}

}  // namespace sombra::gpu
