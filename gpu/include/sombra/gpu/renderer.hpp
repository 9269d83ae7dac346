#pragma once
// The Vulkan renderer: every GPU shadow method computes the same shadow mask (1 lit, 0 shadow)
// from the same G-buffer (world position, normal, triangle ID, depth-stencil) of one view.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sombra/image/gbuffer.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::gpu {

struct DeviceOptions {
  // Substring of the device name to use; empty picks a discrete or integrated GPU if there is
  // one, else the first other device (lavapipe, a CPU).
  std::string deviceName;
  // VK_LAYER_KHRONOS_validation with a messenger that counts its errors (validationErrors()).
  bool validation = false;
};

struct MethodOptions {
  std::string method = "rt";                 // one of methodNames()
  bool rebuildEveryFrame = false;            // rt: rebuild the acceleration structures every frame
  std::string algorithm = "reference-edge";  // cpusv: CPU silhouette algorithm (parseAlgorithm)
  std::string kernel = "threads";            // cpusv: CPU kernel (parseKernel)
  uint32_t warmupFrames = 2;                 // rendered first, their times discarded
  uint32_t measuredFrames = 3;               // > 0; stage times are means over these
};

struct Rendering {
  // Read back from the GPU after the last frame: position, normal and triangle ID of every pixel
  // (triangle kNoHit and zero vectors on the background), and the method's mask.
  GBuffer gbuffer;
  std::vector<uint8_t> mask;
  // Mean GPU time of each stage in ms (timestamp queries), plus CPU stages of the method
  // (names ending in "_cpu"). "total" is the GPU time of the whole frame, G-buffer to mask.
  std::map<std::string, double> stageMs;
  // Bytes of every buffer and image, by owner: "gbuffer" (G-buffer, mask, the scene's vertex and
  // index buffers) and the method's name (acceleration structures, volume geometry, uploads).
  std::map<std::string, uint64_t> memoryBytes;
};

// The GPU methods: rt, cssv, cpusv.
const std::vector<std::string>& methodNames();

class Renderer {
 public:
  // Creates a headless Vulkan 1.3 instance and device. Throws InputError("--device", ...) when no
  // device matches options.deviceName, std::runtime_error when Vulkan, a Vulkan 1.3 device or the
  // validation layer is missing.
  explicit Renderer(const DeviceOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const std::string& deviceName() const;
  // Errors that the validation layer reported so far, and the first few of their messages.
  uint64_t validationErrors() const;
  const std::vector<std::string>& validationMessages() const;

  // Renders scene.camera's view with scene.light, width x height pixels (both > 0), with the
  // method's warm-up and measured frames. Throws InputError("--method", ...) for an unknown method
  // and std::runtime_error naming the missing feature (e.g. "method rt needs VK_KHR_ray_query")
  // when the device cannot run it.
  Rendering render(const Scene& scene, uint32_t width, uint32_t height, const MethodOptions& options);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace sombra::gpu
