#pragma once
// Hooks into the renderer for tests only: not part of the API (tests reach this header through an
// include path of their own), and nothing in the library sets them.
#include <cstdint>
#include <functional>
#include <vector>

namespace sombra::gpu {

struct RendererHooks {
  // When set: after the method has written the mask of light `light`, the renderer overwrites the
  // pixels it returns (indices into the image) with kMaskDoubt (glsl/mask_values.glslh) in every
  // frame, as if the method doubted its decision there.
  std::function<std::vector<uint32_t>(uint32_t light)> forceDoubt;
  // When set: Session::record() leaves out its last barrier (the mask's release to the host's
  // reads), which synchronization validation must then report.
  bool skipMaskRelease = false;
};

// The process's hooks.
RendererHooks& rendererHooks();

// `deviceLimit`, or less where the environment variable `variable` holds a smaller whole number
// (at least 1): how tests make a method split or stride its work on a small scene, as it would
// past the device's limit on a large one.
uint64_t limitFromEnvironment(const char* variable, uint64_t deviceLimit);

}  // namespace sombra::gpu
