#pragma once
// Every GPU method by name: the one place a new method is added.
#include <memory>
#include <string>
#include <vector>

#include "shadow_method.hpp"

namespace sombra::gpu {

struct MethodEntry {
  std::string name;
  // `gbuffer` must outlive the method; throws std::runtime_error naming a missing device feature.
  std::unique_ptr<ShadowMethod> (*create)(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                          const MethodOptions& options);
  // Counts shadow volumes in the stencil buffer: takes MethodOptions::zPass.
  bool stencil = false;
};

// In the order methodNames() lists them.
const std::vector<MethodEntry>& methodRegistry();

// Throws InputError("--method", ...) listing the methods for an unknown name, and
// InputError("--zpass", ...) for z-pass with a method that does not count stencils.
std::unique_ptr<ShadowMethod> createMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                           const MethodOptions& options);

}  // namespace sombra::gpu
