#include "methods/dpsm/dpsm_method.hpp"

#include "shadow_maps/shadow_map_method.hpp"

namespace sombra::gpu {

std::unique_ptr<ShadowMethod> createDpsmMethod(const MethodSetup& setup) {
  const std::string& c = setup.options.paraboloidCulling;
  const ShadowMapCulling culling = c == "none"      ? ShadowMapCulling::None
                                   : c == "objects" ? ShadowMapCulling::Objects
                                                    : ShadowMapCulling::Frustum;
  return createShadowMapMethod(setup, ShadowMapKind::Paraboloid, culling);
}

}  // namespace sombra::gpu
