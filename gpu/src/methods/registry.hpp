#pragma once
// Every method by name with its traits: the one place a new method is added.
#include <memory>
#include <vector>

#include "shadow_method.hpp"

namespace sombra::gpu {

struct MethodEntry {
  MethodTraits traits;
  // Null for CPU methods (traits.onDevice false), which the renderer does not run.
  std::unique_ptr<ShadowMethod> (*create)(const MethodSetup& setup) = nullptr;
};

// In the order methodTraits() lists them.
const std::vector<MethodEntry>& methodRegistry();

// Throws InputError(input::kMethod, ...) for a CPU method (rt-cpu), OptionError for a non-default
// value of an option the method does not take or a value of one it takes that setOptionValue()
// refuses, and UnsupportedError
// ("method <name> needs <feature>") for a device feature it lacks.
std::unique_ptr<ShadowMethod> createMethod(const Context& context, SceneResources& scene, const GBufferPass& gbuffer,
                                           const MethodOptions& options);

// The features of `traits` that `context`'s device lacks (or has disabled).
std::vector<DeviceFeature> missingFeatures(const Context& context, const MethodTraits& traits);

}  // namespace sombra::gpu
