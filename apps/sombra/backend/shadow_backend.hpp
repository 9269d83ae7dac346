#pragma once
// One shadow method set up for one scene and image size, rendering frame after frame: a
// gpu::Session for the Vulkan methods, the tile tracer (sombra/reference/tile_tracer.hpp) on the
// CPU's threads for rt-cpu. The CLI (MethodRunner) and the viewer (FrameSource) both render
// through it, so the same method gives both the same G-buffer, masks, shaded image, stage times
// and memory.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sombra/gpu/renderer.hpp"
#include "sombra/reference/tile_tracer.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::cli {

class ShadowBackend {
 public:
  virtual ~ShadowBackend() = default;

  // Sets the method up for frames now rather than at the first render(), so that what it cannot
  // do is thrown here (as gpu::Renderer::open()).
  virtual void setUp() = 0;
  // Both > 0; the next frame renders at the new size.
  virtual void resize(uint32_t width, uint32_t height) = 0;
  // `view` (at least one light), read back: the options' warmupFrames frames, whose times are
  // dropped, then measuredFrames frames whose stage times (stage names in gpu/stages.hpp) are
  // averaged; the images are the last frame's. Stages: the method's, kGBuffer, kShading, kShadow,
  // with several lights shadowOfLight(i), and kTotal; the reference adds kBvhBuild to the first
  // frame it renders, and traces every frame once (it has nothing to warm up).
  virtual gpu::Rendering render(const gpu::FrameView& view) = 0;
  // Times along a camera path: the options' warmupFrames frames from frames.front(), then every
  // frame `repeat` times (as gpu::Renderer::renderPath). The reference shades no path frame: its
  // kTotal is kGBuffer + kShadow.
  virtual gpu::PathTimes renderPath(const std::vector<gpu::FrameView>& frames, uint32_t repeat,
                                    const gpu::Progress& progress) = 0;
  // Moves the scene's positions (same triangles) for the frames that follow, as
  // gpu::Session::updatePositions (the rt-cpu backend builds its BVH again); the next render()'s
  // stage times hold its cost as gpu::stage::kUpdate. Throws std::invalid_argument as it.
  virtual void updatePositions(std::span<const glm::vec3> positions) = 0;
  // Hands back a rendering this backend gave, whose storage the next render() may reuse (the CPU
  // backend writes its next frame into it: no allocation, no first touch of fresh pages).
  virtual void recycle(gpu::Rendering spent) { (void)spent; }
  // The Vulkan methods' session, set up, for a host recording frames into its own command buffers
  // (Session::record; the viewer); null for rt-cpu, whose frames are made on the CPU.
  virtual gpu::Session* session() { return nullptr; }
};

// How rt-cpu's render() traces a frame: the G-buffer and then each light's mask, each stage timed
// (Staged: the CLI's figures), or the G-buffer and the first light's mask in one pass over the
// tiles (TileTracer::traceFrame(), the same bits; the viewer), whose stage times are kTotal and
// kShading only, as the pass has no G-buffer time of its own.
enum class CpuFrame { Staged, OnePass };

// The device a method runs on, as benchmark rows and reports name it: for rt-cpu the CPU with the
// threads it uses ("CPU: 2 threads, <model>"), else `gpuDevice`, the Vulkan device's name.
std::string methodDevice(const gpu::MethodTraits& method, const std::string& gpuDevice);

// options.method for `scene` (which must outlive the backend) at width x height: on `renderer`
// for a Vulkan method (it must outlive the backend), on the CPU for rt-cpu, where `renderer` may be
// null, `tiles`, when given, is the scene's tile tracer (else one is built) and `frame` says how
// render() traces.
std::unique_ptr<ShadowBackend> openShadowBackend(gpu::Renderer* renderer, const Scene& scene, uint32_t width,
                                                 uint32_t height, const gpu::MethodOptions& options,
                                                 std::shared_ptr<const TileTracer> tiles = nullptr,
                                                 CpuFrame frame = CpuFrame::Staged);

}  // namespace sombra::cli
