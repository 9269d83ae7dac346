#include "renderer_hooks.hpp"

namespace sombra::gpu {

RendererHooks& rendererHooks() {
  static RendererHooks hooks;
  return hooks;
}

}  // namespace sombra::gpu
