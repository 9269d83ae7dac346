#pragma once
// The Vulkan renderer: every GPU shadow method computes the same shadow mask (1 lit, 0 shadow)
// from the same G-buffer (world position, normal, triangle ID, depth-stencil) of one view.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sombra/image/gbuffer.hpp"
#include "sombra/image/image.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::gpu {

struct DeviceOptions {
  // Substring of the device name to use; empty picks a discrete or integrated GPU if there is
  // one, else the first other device (lavapipe, a CPU).
  std::string deviceName;
  // VK_LAYER_KHRONOS_validation with a messenger that counts its errors (validationErrors()).
  bool validation = false;
  // Features treated as missing even where the device has them, to try the paths of devices
  // without them: any of deviceFeatureNames(). An unknown name is an InputError("--disable-feature").
  std::vector<std::string> disabledFeatures;
};

// The optional device features methods check: rayQuery, depthClamp, geometryShader,
// tessellationShader, subgroupBallot, subgroupArithmetic.
const std::vector<std::string>& deviceFeatureNames();

struct MethodOptions {
  std::string method = "rt";                 // one of methodNames()
  bool rebuildEveryFrame = false;            // rt: rebuild the acceleration structures every frame
  std::string algorithm = "reference-edge";  // cpusv: CPU silhouette algorithm (parseAlgorithm)
  std::string kernel = "threads";            // cpusv: CPU kernel (parseKernel)
  bool zPass = false;                        // stencil methods: z-pass (Alg. 1) instead of z-fail (Alg. 3)
  uint32_t warmupFrames = 2;                 // rendered first, their times discarded
  uint32_t measuredFrames = 3;               // > 0; stage times are means over these
};

struct Rendering {
  // Read back from the GPU after the last frame: position, normal and triangle ID of every pixel
  // (triangle kNoHit and zero vectors on the background), and the method's mask.
  GBuffer gbuffer;
  std::vector<uint8_t> mask;
  sombra::Image shaded;  // RGB, Lambert + ambient under the mask, shaded on the GPU
  // Mean GPU time of each stage in ms (timestamp queries), plus CPU stages of the method
  // (names ending in "_cpu"). "total" is the GPU time of the whole frame, G-buffer to shading;
  // "shadow" that of the method's stages alone (total - gbuffer - shading).
  std::map<std::string, double> stageMs;
  // Bytes of every buffer and image, by owner: "gbuffer" (G-buffer, mask, the scene's vertex and
  // index buffers) and the method's name (acceleration structures, volume geometry, uploads).
  std::map<std::string, uint64_t> memoryBytes;
};

// Times of a camera path: per camera, the mean over its repeats of every stage (as
// Rendering::stageMs), and the memory of the method.
struct PathTimes {
  std::vector<std::map<std::string, double>> frameStageMs;
  std::map<std::string, uint64_t> memoryBytes;
};

// Called after each submitted frame with the frames submitted so far and the total.
using Progress = std::function<void(uint32_t done, uint32_t total)>;

// The GPU methods: rt, cssv, cpusv, ...
const std::vector<std::string>& methodNames();
// Whether `name` is a stencil shadow-volume method (which takes MethodOptions::zPass).
bool isStencilMethod(const std::string& name);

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

  // Renders options.warmupFrames frames from cameras.front(), then every camera `repeat` times
  // (repeat > 0, cameras not empty) with the method set up once: frames are recorded and
  // submitted back to back, and their timestamps read when their slot of the ring comes round.
  // options.measuredFrames is not used. Throws as render().
  PathTimes renderPath(const Scene& scene, uint32_t width, uint32_t height, const MethodOptions& options,
                       const std::vector<Camera>& cameras, uint32_t repeat, const Progress& progress = {});

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace sombra::gpu
