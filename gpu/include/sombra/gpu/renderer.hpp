#pragma once
// The Vulkan renderer: every GPU shadow method computes the same shadow mask (1 lit, 0 shadow)
// from the same G-buffer (world position, normal, triangle ID, depth-stencil) of one view.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <vulkan/vulkan_core.h>

#include "sombra/gpu/methods.hpp"
#include "sombra/image/gbuffer.hpp"
#include "sombra/image/image.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::gpu {

struct DeviceOptions {
  // Substring of the device name to use; empty picks a discrete or integrated GPU if there is
  // one, else the first other device (lavapipe, a CPU).
  std::string deviceName;
  // VK_LAYER_KHRONOS_validation with a messenger that counts its errors (validationErrors()),
  // synchronization validation included: every hazard between passes is an error.
  bool validation = false;
  // Features treated as missing even where the device has them, to try the paths of devices
  // without them: any of deviceFeatureNames(). An unknown name is an InputError("--disable-feature").
  std::vector<std::string> disabledFeatures;
};

// A Vulkan device the caller made and keeps, for sombra to work on inside the caller's renderer.
// Contract:
// - `instance` comes from the system Vulkan loader (libvulkan.so.1) with API version >= 1.3;
//   `physicalDevice` is one of its devices and `device` was created on it with queue
//   `queueIndex` of `queueFamily`, a family with graphics, compute and timestamps.
// - `enabledFeatures` is the VkPhysicalDeviceFeatures2 chain `device` was created with (its pNext
//   may hold VkPhysicalDeviceVulkan12Features, ...Vulkan13Features, ...AccelerationStructure-
//   FeaturesKHR, ...RayQueryFeaturesKHR; others are ignored), read only in the Renderer's
//   constructor. Vulkan 1.3's dynamicRendering, synchronization2 and maintenance4 must be on;
//   sombra uses only the features it finds enabled there and in `enabledExtensions` (a method
//   that needs one left off throws UnsupportedError naming it, as on any device lacking it).
// - Ownership: sombra destroys neither instance nor device; they must outlive the Renderer.
// - Threading: sombra records, submits to the queue and waits on its own fences from the thread
//   calling Renderer/Session functions; the caller must not use that queue at the same time
//   (vkQueueSubmit's external synchronization) and owns every other queue.
struct ExternalDevice {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;
  uint32_t queueIndex = 0;
  const VkPhysicalDeviceFeatures2* enabledFeatures = nullptr;
  std::vector<std::string> enabledExtensions;
  std::vector<std::string> disabledFeatures;  // as DeviceOptions::disabledFeatures
};

// How the GPU times a frame (MethodOptions::timing). Timing never changes the masks or the image:
// no pass relies on the timer for its ordering.
enum class Timing {
  Off,     // no timestamps: stageMs holds the CPU stages alone
  Stages,  // a timestamp and an execution barrier after every stage: each stage, "total" and "shadow"
  Frame,   // two timestamps, at the frame's start and end, nothing between the stages: "total_frame"
  Both,    // every frame rendered twice, timed Stages and Frame (which first alternates): all of the above
};

// "off" | "stages" | "frame" | "both"; throws InputError("--timing", ...) for another spelling.
Timing parseTiming(const std::string& spelling);
const char* toString(Timing timing);

// A value other than the default of an option the method does not take (MethodTraits::options)
// is an InputError naming the option's flag.
struct MethodOptions {
  std::string method = "rt";                 // one of methodNames(), a Vulkan method
  bool rebuildEveryFrame = false;            // rt (--rt-rebuild): rebuild the acceleration structures every frame
  std::string algorithm = "reference-edge";  // cpusv (--algorithm): CPU silhouette algorithm (parseAlgorithm)
  std::string kernel = "threads";            // cpusv (--kernel): CPU kernel (parseKernel)
  // Stencil methods (--counting): "zpass" counts the volume faces in front of each sample (Alg. 1)
  // from the camera's own count, "zfail" those behind it with caps (Alg. 3); "auto" takes z-pass
  // wherever it is exact, which with the camera's count is everywhere (the camera inside volumes too).
  std::string counting = "auto";
  // Stencil methods (--volume-counter): "stencil" counts in the 8-bit stencil, which reads 256 k
  // overlapping volumes as none; "float" in a float colour attachment, exact up to 2^24; "auto"
  // takes the stencil for a light unless volumeOverlapBound() says more than 255 volumes may overlap.
  std::string volumeCounter = "auto";
  // cssv, cpusv, hssv, gssv, vssv, tssv (--extrusion): "finite" clips the sides under z-pass to the
  // faces of the scene's box that have the camera on their inner side, where every segment from
  // the camera to a receiver runs (ShadowVolumePass::sideClip); "infinite" rasterizes them to
  // infinity. Z-fail keeps infinite, closed volumes either way.
  std::string extrusion = "finite";
  // Stencil methods (--scissor): "box" draws the volumes within a scissor rectangle around the
  // scene's box as the camera projects it (thesis Sec. 3.1.6), outside which no pixel holds a
  // receiver; "off" within the whole image.
  std::string scissor = "box";
  // Shadow maps (sm, cube, dpsm); the flags and their meaning are in methodOptionSchemas().
  uint32_t smSize = 1024;                    // --sm-size: a power of two in [256, 8192] within the device's limits
  std::string smDepthFormat = "d32";         // --sm-depth-format: d32 | d16
  float depthBias = 1.0f;                    // --depth-bias
  float slopeBias = 2.0f;                    // --slope-bias
  float normalOffset = 1.0f;                 // --normal-offset, texel footprints
  std::optional<glm::vec3> spotDirection;    // sm (--spot-direction): non-zero; none: towards the scene's centre
  float spotFovDegrees = 90.0f;              // sm (--spot-fov): in (0, 170]
  std::string cubeCulling = "efc";           // cube (--cube-culling): none | objects | efc
  std::string paraboloidCulling = "pc";      // dpsm (--paraboloid-culling): none | objects | pc
  // The layers (bit i: cube face i, paraboloid i) a shadow map may draw into; the others stay
  // empty (lit). Not a CLI option: tests drop a layer that culling keeps to show it was needed.
  uint32_t shadowMapLayers = ~0u;
  uint32_t ptsvBranching = 32;               // ptsv (--ptsv-branching): 8, 16, 32 or 64 children per hierarchy cell
  // ptsv: (triangle, cell) pairs per traversal queue; 0 sizes them from the scene and view. Not a
  // CLI option: smaller queues only move work to the depth-first path of a full queue (tests use
  // that to check that the mask stays the same).
  uint32_t ptsvQueuePairs = 0;
  std::string cptsvMemoryReduction = "auto";  // cptsv (--cptsv-memory-reduction): auto | on | off
  // cptsv with the memory reduction: clusters the pool holds; 0 sizes it from the view. Not a CLI
  // option: a small pool only sends cells to the sample-by-sample path (tests check the mask).
  uint32_t cptsvPoolClusters = 0;
  uint64_t memoryBudgetMiB = 0;               // ptsv, cptsv, dpsv (--memory-budget): 0 is no budget
  std::string dpsvTraversal = "stack";        // dpsv (--dpsv-traversal): stack | hybrid | stackless
  bool dpsvCoherent = true;                  // dpsv (--dpsv-coherent): on | off
  uint32_t dpmSize = 512;                    // dpm (--dpm-size): texels per side of each light-space face
  // dpm: (triangle, texel) pairs the light-space grid holds; 0 sizes them from the scene. Not a CLI
  // option: a texel whose list does not fit has its samples test every triangle (tests check the mask).
  uint64_t lightGridNodes = 0;
  uint32_t oftsSize = 512;                   // ofts (--ofts-size): texels per side of each face of the IZB heads
  std::string hssvIds = "compressed";        // hssv (--hssv-ids): compressed | expanded octree edge IDs on the GPU
  // Every Vulkan method (--gbuffer-planes): "vertex" computes each triangle's plane in the vertex
  // stage of a non-indexed G-buffer draw, "fragment" in every fragment; the G-buffer is the same.
  std::string gbufferPlanes = "vertex";
  // Every Vulkan method (--shading-group): the work-group shape of the shading pass, "64x1" (one
  // row segment per group) or "8x8"; the shaded image is the same.
  std::string shadingGroup = "64x1";
  bool oftsDepthBound = true;                // ofts (--ofts-depth-bound): skip texels nearer the light than the triangle
  std::string oftsCoverage = "auto";         // ofts (--ofts-coverage): auto | compute | raster
  uint32_t oftsHeatSize = 512;               // ofts (--ofts-heat-size): texels per side of each face of the heat map
  uint32_t oftsReprojectionThreshold = 0;    // ofts (--ofts-reprojection-threshold): samples per heat texel; 0: off
  uint32_t warmupFrames = 2;                 // rendered first, their times discarded
  uint32_t measuredFrames = 3;               // > 0; stage times are means over these
  Timing timing = Timing::Stages;
};

// The value of `option` in `options` as the CLI spells it ("" for a spot direction left to its
// default).
std::string optionValue(const MethodOptions& options, MethodOption option);
// Sets `option` from that spelling. Throws InputError(flag, ...) for a value that is not a choice of
// the option, not a number where it takes one, or a spot direction that is not three finite
// numbers with a non-zero length. Ranges that depend on the device are the method's to check.
void setOptionValue(MethodOptions& options, MethodOption option, const std::string& value);

// What one frame shows: the camera and the lights, each of which gets its own mask.
struct FrameView {
  Camera camera;
  std::vector<glm::vec4> lights;  // homogeneous (w > 0 point, w = 0 directional), at least one
};

struct Rendering {
  // Read back from the GPU after the last frame: position, normal and triangle ID of every pixel
  // (triangle kNoHit and zero vectors on the background), and the method's mask of each light,
  // in the order of FrameView::lights (1 lit, 0 shadow).
  GBuffer gbuffer;
  std::vector<std::vector<uint8_t>> masks;
  sombra::Image shaded;  // RGB, ambient + Lambert of every light under its mask, shaded on the GPU
  // Mean GPU time of each stage in ms (timestamp queries; names in stages.hpp), summed over the
  // lights, plus CPU stages of the method (names ending in "_cpu"). "total" is the GPU time of the
  // whole frame, G-buffer to shading; "shadow" that of the method's stages alone
  // (total - gbuffer - shading). With several lights, "shadow_light<i>" (stage::shadowOfLight) is
  // the GPU time of light i's stages.
  std::map<std::string, double> stageMs;
  // Bytes of every buffer and image, by owner: "gbuffer" (G-buffer, mask, the scene's vertex and
  // index buffers) and the method's name (acceleration structures, volume geometry, uploads).
  std::map<std::string, uint64_t> memoryBytes;
};

// Times of a camera path: per camera, the mean over its repeats of every stage (as
// Rendering::stageMs), and the memory of the method.
struct PathTimes {
  std::vector<std::map<std::string, double>> frameStageMs;
  // Per camera, the means of what the method counts per frame: shadow maps report
  // "shadow_map_layers" (faces or paraboloids drawn, summed over the lights, Fig. 4.7).
  std::vector<std::map<std::string, double>> frameCounts;
  std::map<std::string, uint64_t> memoryBytes;
};

// Called after each submitted frame with the frames submitted so far and the total.
using Progress = std::function<void(uint32_t done, uint32_t total)>;

// One method set up for one scene, rendering frame after frame, as a viewer or a host renderer
// keeps it (Renderer::open): cameras and lights change per frame without any rebuild, and
// resize() remakes only what is sized to the view (G-buffer, masks, shading and the method's
// passes over them), keeping what depends on the scene alone (adjacency, octrees, uploaded
// geometry). A session must not outlive its Renderer; sessions and render() calls may interleave.
class Session {
 public:
  Session(Session&&) noexcept;
  Session& operator=(Session&&) noexcept;
  ~Session();

  uint32_t width() const;
  uint32_t height() const;
  // Both > 0; the next frame renders at the new size.
  void resize(uint32_t width, uint32_t height);
  // Renders one frame of `view` and reads it back, as Renderer::render() with one measured frame
  // and no warm-up (stageMs are this frame's). A frame with another number of lights than the
  // last remakes what resize() remakes. Throws as Renderer::render().
  Rendering render(const FrameView& view);
  // As render(view), with the caller's G-buffer in place of the samples sombra rasterizes:
  // `gbuffer` is width() x height(), world positions, normals facing the camera and triangle IDs
  // of the session's scene (kNoHit on the background), e.g. from the caller's own renderer. The
  // methods that test samples (rt, ptsv, the shadow maps) test its positions and skip its
  // triangles as their own; the stencil methods count volumes at the depth sombra rasterizes for
  // view.camera, so for them it must come from that camera (its samples only shade). Rendering::
  // gbuffer is `gbuffer` as the GPU held it. Throws std::invalid_argument for another size, a
  // triangle ID out of range or a hit sample that is not finite.
  Rendering render(const FrameView& view, const GBuffer& gbuffer);

 private:
  friend class Renderer;
  Rendering render(const FrameView& view, const GBuffer* given);
  struct Impl;
  explicit Session(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class Renderer {
 public:
  // Creates a headless Vulkan 1.3 instance and device. Throws InputError("--device", ...) when no
  // device matches options.deviceName, std::runtime_error when Vulkan, a Vulkan 1.3 device or the
  // validation layer is missing.
  explicit Renderer(const DeviceOptions& options);
  // Works on the caller's device (ExternalDevice's contract). Throws UnsupportedError naming what
  // the device lacks (Vulkan 1.3, the queue's abilities, a required feature left off) and
  // std::invalid_argument when a handle is null. validationErrors() stays 0: validation is the
  // caller's instance's.
  explicit Renderer(const ExternalDevice& device);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const std::string& deviceName() const;
  // The Vulkan driver's name and version string (VkPhysicalDeviceDriverProperties), e.g.
  // "llvmpipe Mesa 25.0.4": benchmarks record it beside the device.
  std::string driverName() const;
  // Errors that the validation layer reported so far, and the first few of their messages.
  uint64_t validationErrors() const;
  const std::vector<std::string>& validationMessages() const;

  // The features of `method`'s traits this device lacks (or has disabled); empty: it runs here.
  std::vector<DeviceFeature> missingFeatures(const MethodTraits& method) const;
  // What ofts' --ofts-coverage `choice` (auto, compute or raster) runs on this device, e.g.
  // "compute", "raster (VK_EXT_conservative_rasterization)", "raster (triangles enlarged in a
  // geometry shader)";
  // throws InputError("--ofts-coverage", ...) for another choice and UnsupportedError where raster
  // cannot run.
  std::string oftsCoverage(const std::string& choice) const;

  // Renders `view` (or scene.camera with scene.light), width x height pixels (both > 0), with the
  // method's warm-up and measured frames. What depends only on the scene (adjacency, octree,
  // uploaded buffers) is kept for the next call with the same scene content, by any method.
  // Throws InputError("--method", ...) for an unknown method or an option it does not take, and
  // UnsupportedError naming the missing feature (e.g. "method rt needs rayQuery") when the device
  // cannot run it.
  Rendering render(const Scene& scene, uint32_t width, uint32_t height, const MethodOptions& options);
  Rendering render(const Scene& scene, uint32_t width, uint32_t height, const MethodOptions& options,
                   const FrameView& view);

  // Renders options.warmupFrames frames from frames.front(), then every frame `repeat` times
  // (repeat > 0, frames not empty, every frame with the same number of lights) with the method set
  // up once: cameras and lights change per frame without any rebuild, frames are recorded and
  // submitted back to back, and their timestamps read when their slot of the ring comes round.
  // options.measuredFrames is not used. Throws as render().
  PathTimes renderPath(const Scene& scene, uint32_t width, uint32_t height, const MethodOptions& options,
                       const std::vector<FrameView>& frames, uint32_t repeat, const Progress& progress = {});

  // Sets up `options.method` for `scene` at width x height (both > 0) for frame-by-frame
  // rendering; options.warmupFrames and measuredFrames are not used. Throws as render().
  Session open(const Scene& scene, uint32_t width, uint32_t height, const MethodOptions& options);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace sombra::gpu
