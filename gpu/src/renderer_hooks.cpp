#include "renderer_hooks.hpp"

#include <algorithm>
#include <cstdlib>

namespace sombra::gpu {

RendererHooks& rendererHooks() {
  static RendererHooks hooks;
  return hooks;
}

uint64_t limitFromEnvironment(const char* variable, uint64_t deviceLimit) {
  const char* limit = std::getenv(variable);
  return limit ? std::clamp<uint64_t>(std::strtoull(limit, nullptr, 10), 1, deviceLimit) : deviceLimit;
}

}  // namespace sombra::gpu
