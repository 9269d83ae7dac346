#pragma once
// The Vulkan renderer: every GPU shadow method computes the same shadow mask (1 lit, 0 shadow)
// from the same G-buffer (world position, normal, triangle ID, depth-stencil) of one view.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <span>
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
  // without them: any of deviceFeatureNames(). An unknown name is an InputError(input::kDisabledFeature).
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
//   constructor (DeviceRequest, device_request.hpp, makes the chain and extension list sombra asks
//   for). Vulkan 1.3's dynamicRendering, synchronization2 and maintenance4 must be on;
//   sombra uses only the features it finds enabled there and in `enabledExtensions` (a method
//   that needs one left off throws UnsupportedError naming it, as on any device lacking it).
// - Ownership: sombra destroys neither instance nor device; they must outlive the Renderer. Its
//   device memory (a few blocks per memory type, DeviceStatistics) and pipelines are freed when
//   the Renderer goes; its pipeline cache is its own file, as on its own device.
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
  // Per light, the pixels whose float decision the method doubted and left to the exact referee
  // (sombra/reference/exact_referee.hpp): masks hold the referee's 0 or 1 there, and where any
  // light has such pixels the frame was shaded again with the final masks.
  std::vector<uint64_t> redecidedPixels;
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
  // Per camera, the means of what the method counts per frame, by the names of stages.hpp's
  // namespace count: shadow maps the layers drawn; stencil methods the lights counted with z-fail
  // (which --counting auto takes where a volume side comes near the camera); every method the
  // pixels it left in doubt summed over the lights (counted on the GPU; this path does not
  // re-decide them, render() does, and their cost is in no stage time).
  std::vector<std::map<std::string, double>> frameCounts;
  std::map<std::string, uint64_t> memoryBytes;
};

// The images of a frame that Session::record() records into the host's command buffer.
struct RecordTargets {
  // The depth the masks are decided at. VK_NULL_HANDLE (the only choice today): sombra rasterizes
  // its own G-buffer of view.camera (world positions, normals, triangle IDs, depth-stencil) inside
  // the recorded commands. A host depth image is refused by every method with UnsupportedError
  // ("method <m> cannot decide at the host's depth image: ..."): each decides at a sample's world
  // position on its own triangle's plane and skips that triangle, and the stencil methods count at
  // sombra's depth; a depth value gives neither the triangle nor the exact point.
  VkImage depth = VK_NULL_HANDLE;
  // Where the masks go. VK_NULL_HANDLE: they stay in sombra's own image (Session::mask(), GENERAL on
  // exit). Else the host's image: R8_UNORM, 2D, width() x height(), one mip level, at least one
  // layer per light (layer i gets light i's mask), TRANSFER_DST usage, exclusive to the session's
  // queue family; sombra copies its mask into it. All its layers go from `maskLayout` (UNDEFINED:
  // its contents may be dropped) to `maskFinalLayout` within the recorded commands.
  VkImage mask = VK_NULL_HANDLE;
  VkImageLayout maskLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageLayout maskFinalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  // The host's first reads of the mask after the recorded commands: the second synchronization
  // scope of the recording's last barrier, which makes the mask's writes visible to them.
  VkPipelineStageFlags2 maskReadStages = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
  VkAccessFlags2 maskReadAccess = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
  // Also shade the frame after the masks, as render() does (ambient plus every light's Lambert term
  // under its mask; 0.5 in doubt counts as lit), into sombra's own image (Session::shaded(), GENERAL
  // on exit), for a host that shows sombra's image as it is (the viewer). Its writes are made
  // visible to `shadedReadStages` with `shadedReadAccess`, the host's first reads of it; the next
  // recorded frame's shading waits for those stages before it writes the image again.
  bool shade = false;
  VkPipelineStageFlags2 shadedReadStages = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
  VkAccessFlags2 shadedReadAccess = VK_ACCESS_2_TRANSFER_READ_BIT;
};

// sombra's own mask image of a session (Session::mask()).
struct MaskImage {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;  // 2D array view of every layer
  VkFormat format = VK_FORMAT_R8_UNORM;
  uint32_t width = 0, height = 0, layers = 0;  // one layer per light of the last frame
  VkImageLayout layout = VK_IMAGE_LAYOUT_GENERAL;  // after every recorded frame
};

// sombra's own shaded image of a session (Session::shaded()), RGBA8 with alpha 255: the shaded
// image of Rendering::shaded.
struct ShadedImage {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  uint32_t width = 0, height = 0;
  VkImageLayout layout = VK_IMAGE_LAYOUT_GENERAL;  // after every recorded frame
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
  // gbuffer is `gbuffer` as the GPU held it. Pixels the method leaves in doubt are re-decided by
  // the referee for view.camera's pixel rays on the given triangles (its samples), so a G-buffer
  // from another view gets those there. Throws std::invalid_argument for another size, a triangle
  // ID out of range or a hit sample that is not finite.
  Rendering render(const FrameView& view, const GBuffer& gbuffer);

  // Records one frame of `view`'s shadow work (sombra's G-buffer of view.camera and every light's
  // method passes; no readback, no shading unless targets.shade) into the host's command buffer `cmd`, which is in the
  // recording state, outside a render pass, and is submitted to a queue of the session's queue
  // family (ExternalDevice::queueFamily) on the session's device. render() records the same
  // commands into its own command buffer, then shades and reads back: record()'s mask is render()'s
  // bit for bit, but for the pixels the method doubts (see the mask values below).
  //
  // Synchronization contract:
  // - Before the call (host side): the commands recorded by the record() call framesInFlight()
  //   calls before this one have completed on the GPU (e.g. their frame's fence has signalled):
  //   this call rewrites the per-frame buffers that frame read. Frames are submitted in the order
  //   they were recorded, each once; render(), resize(), a frame with another number of lights
  //   than the last and the Session's destruction need every recorded frame completed (they may
  //   wait for the device to be idle).
  // - Before the commands (GPU side): nothing. sombra's own images and buffers are ordered after
  //   every earlier command of the queue (first barriers with srcStage ALL_COMMANDS); the host's
  //   mask image is transitioned from targets.maskLayout after ALL_COMMANDS with MEMORY_READ |
  //   MEMORY_WRITE. The host's images other than targets.mask are not touched.
  // - After the commands: the mask is written and visible to targets.maskReadStages with
  //   targets.maskReadAccess (default: fragment and compute shaders, sampled or storage reads): the
  //   host reads it there with no barrier of its own; any other first read needs the host's barrier
  //   chained after those stages. Layout: GENERAL in sombra's own image (Session::mask()),
  //   targets.maskFinalLayout in the host's. The next recorded frame's first barrier waits for
  //   every earlier command, so the host may keep reading the mask until then.
  // - Mask values (R8_UNORM, the same in both images): 1.0 lit, 0.0 shadow, and 0.5 where the
  //   method's float decision is in doubt (a read value above 0.75 is lit, below 0.25 shadow, in
  //   between in doubt). render() has the exact referee decide those pixels on the CPU
  //   (Rendering::redecidedPixels counts them; 0 on most frames); record() leaves them to the
  //   host's shading.
  // Throws as render(), UnsupportedError for targets.depth (see RecordTargets) and
  // std::invalid_argument for a null command buffer; after a throw `cmd` may hold part of the
  // frame: reset it, do not submit it.
  void record(VkCommandBuffer cmd, const FrameView& view, const RecordTargets& targets = {});
  // sombra's own mask image: the same image from frame to frame, remade (the handles change) by
  // resize() and by a frame with another number of lights than the last.
  MaskImage mask() const;
  // sombra's own shaded image (RecordTargets::shade), remade as mask() is.
  ShadedImage shaded() const;
  // The frames record() keeps per-frame buffers for (see its contract).
  static uint32_t framesInFlight();

  // Moves the scene: `positions` (world coordinates, as many as Scene::positions, finite) replace
  // the scene's positions over the same triangles, for every frame after this call; a rigid move
  // of a mesh is this call with its positions transformed. Waits for the frames in flight, then
  // brings everything built from the positions up to date as the method's traits say
  // (MethodTraits::positionUpdate): the uploaded positions in place; rt's acceleration structures
  // rebuilt in place; dpsv and dpm, which build their structures in every frame, nothing more; any
  // other method made again on the moved scene, which builds its adjacency (whose welded order
  // follows the positions), octree, tree or constants anew. Returns its wall time in
  // ms, which the next frame's Rendering::stageMs also reports as stage::kUpdate. Resources this
  // session shares with another session (sessions of one scene share them) are not moved under
  // it: its first update then sets the scene up anew for it alone. Throws std::invalid_argument
  // for another count or a position that is not finite.
  double updatePositions(std::span<const glm::vec3> positions);

 private:
  friend class Renderer;
  Rendering render(const FrameView& view, const GBuffer* given);
  struct Impl;
  explicit Session(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// What the renderer holds on its device: its memory pool's blocks and its pipelines.
struct DeviceStatistics {
  // Device-memory objects (vkAllocateMemory) of the pool and their bytes: buffers and images are
  // sub-allocated from a few large blocks per memory type, so this is at least what
  // Rendering::memoryBytes counts of the live resources, and usually more.
  uint64_t memoryBlocks = 0;
  uint64_t memoryBlockBytes = 0;
  // Pipelines made so far (every one while a method is set up, never while a frame records), and
  // how many of them the driver found in the pipeline cache (0 where it does not report it).
  uint64_t pipelinesCreated = 0;
  uint64_t pipelineCacheHits = 0;
  // Times a method's set-up was handed a compute pipeline that an earlier one made from the same
  // shader, constants and layout, instead of making it again: the renderer keeps each one it makes
  // until it goes, since lavapipe takes seconds over a large shader every time.
  uint64_t pipelinesShared = 0;
  // The pipeline cache's file (in $XDG_CACHE_HOME/sombra, else ~/.cache/sombra; one per device),
  // read when the renderer is made and written back when it is destroyed; empty with the
  // environment variable SOMBRA_PIPELINE_CACHE=off. A corrupt file or one of another device or
  // driver is ignored with a warning (spdlog) naming it.
  std::string pipelineCacheFile;
  bool pipelineCacheLoaded = false;  // the file was valid and handed to the driver
};

class Renderer {
 public:
  // Creates a headless Vulkan 1.3 instance and device. Throws InputError(input::kDevice, ...) when no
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
  DeviceStatistics deviceStatistics() const;

  // The features of `method`'s traits this device lacks (or has disabled); empty: it runs here.
  std::vector<DeviceFeature> missingFeatures(const MethodTraits& method) const;
  // What ofts' coverage `choice` (LightGridOptions::oftsCoverage) runs on this device: "compute",
  // "raster (VK_EXT_conservative_rasterization)" or "raster (triangles enlarged in a geometry
  // shader)"; throws UnsupportedError where raster cannot run.
  std::string oftsCoverage(LightGridOptions::Coverage choice) const;

  // Renders `view` (or scene.camera with scene.light), width x height pixels (both > 0), with the
  // method's warm-up and measured frames. What depends only on the scene (adjacency, octree,
  // uploaded buffers) is kept for the next call with the same scene content, by any method.
  // Throws InputError(input::kMethod, ...) for an unknown method, OptionError for an option it does not
  // take or a value no option has, and UnsupportedError naming the missing feature (e.g. "method rt needs rayQuery") when the device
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
