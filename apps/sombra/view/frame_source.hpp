#pragma once
// The viewer's frames from the method picked, through the ShadowBackend the CLI's render uses (a
// gpu::Session for Vulkan methods, the tile tracer for rt-cpu): the same G-buffer, mask, shaded
// image and stage times, but for rt-cpu, which traces the G-buffer and mask in one pass
// (CpuFrame::OnePass: kTotal and kShading). The renderer works on the presenter's device (gpu::ExternalDevice), so a
// Vulkan method's frame can stay there (record()); render() reads a frame back to host memory.
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "shadow_backend.hpp"
#include "sombra/gpu/renderer.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/tile_tracer.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::cli::view {

struct Frame {
  GBuffer gbuffer;
  std::vector<uint8_t> mask;  // of the first light; 1 lit
  Image shaded;               // RGB
  std::map<std::string, double> stageMs;
  std::map<std::string, uint64_t> memoryBytes;
};

class FrameSource {
 public:
  // The scene must outlive the source; so must `device`'s device (the presenter's).
  FrameSource(const Scene& scene, const gpu::ExternalDevice& device);
  ~FrameSource();

  // The device's features `method` lacks (empty: it runs; rt-cpu always does).
  std::vector<gpu::DeviceFeature> missingFeatures(const gpu::MethodTraits& method) const;
  const std::string& deviceName() const { return renderer_.deviceName(); }

  // Sets up options.method at width x height, one frame per render() without warm-up. Throws as
  // gpu::Renderer::open(); on a throw the method in use before stays.
  void open(const gpu::MethodOptions& options, uint32_t width, uint32_t height);
  // Remakes what is sized to the view when the size changed.
  void resize(uint32_t width, uint32_t height);
  const std::string& method() const { return method_; }
  // The frame of `view` read back to host memory (Vulkan methods) or made there (rt-cpu).
  Frame render(const gpu::FrameView& view);
  // A Vulkan method: the method renders on the device, so record() is there.
  bool onDevice() const { return backend_->session() != nullptr; }
  // With onDevice(): records the frame of `view` and its shading into `cmd` (Session::record's
  // contract: the previous recorded frame has completed before this call) and returns sombra's
  // shaded image, written and visible to transfer reads when `cmd`'s commands have run.
  gpu::ShadedImage record(VkCommandBuffer cmd, const gpu::FrameView& view);
  // Frames render() read back from the device so far (rt-cpu's frames are made on the CPU).
  uint64_t readbacks() const { return readbacks_; }
  // Moves the scene to `positions` (the scene passed in must hold them already: a method opened
  // later opens on it), as ShadowBackend::updatePositions, and drops the BVHs built from the old ones.
  void updatePositions(std::span<const glm::vec3> positions);
  // The renderer's memory-pool blocks (the panel's memory of a recorded frame).
  gpu::DeviceStatistics deviceStatistics() const { return renderer_.deviceStatistics(); }
  // Gives a frame's storage (its image `shaded` apart) back to the method for the next render().
  void recycle(Frame frame, Image shaded);

  // The exact reference's BVH, built on first use (for the difference overlay).
  const EmbreeScene& reference();

 private:
  // rt-cpu's tile tracer, built on first use and kept across methods.
  std::shared_ptr<const TileTracer> sharedTiles();

  const Scene& scene_;
  gpu::Renderer renderer_;
  std::string method_;
  uint32_t width_ = 0, height_ = 0;
  std::unique_ptr<ShadowBackend> backend_;
  std::shared_ptr<const EmbreeScene> embree_;
  std::shared_ptr<const TileTracer> tiles_;
  uint64_t readbacks_ = 0;
};

}  // namespace sombra::cli::view
