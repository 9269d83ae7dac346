#pragma once
// What every GPU shadow method does after the G-buffer pass of a frame, once per light.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "frame_inputs.hpp"
#include "gbuffer/gbuffer_pass.hpp"
#include "scene_resources.hpp"
#include "sombra/gpu/renderer.hpp"

namespace sombra::gpu {

// What a method is made from: the device, the scene's shared resources, the G-buffer it reads and
// its options. All of them outlive the method. The registry has checked the device features of
// the method's traits and the options it takes before the method is made.
struct MethodSetup {
  const Context& context;
  SceneResources& scene;
  const GBufferPass& gbuffer;
  const MethodOptions& options;
};

class ShadowMethod {
 public:
  virtual ~ShadowMethod() = default;

  // Host work for the frame about to be recorded in `slot` (< kFramesInFlight), whose previous
  // frame has completed, seen through `view` (cpusv: silhouette extraction and upload for each of
  // `lights`). Adds its CPU times in ms to `cpuMs`.
  virtual void prepare(uint32_t slot, const ViewConstants& view, const std::vector<glm::vec4>& lights,
                       std::map<std::string, double>& cpuMs) {
    (void)slot;
    (void)view;
    (void)lights;
    (void)cpuMs;
  }

  // Records the method's stages for frame.light, each followed by frame.mark(). On entry the
  // G-buffer is as GBufferPass::record() leaves it, and earlier lights' passes of the frame may
  // have run; on exit mask layer frame.lightIndex (GENERAL) is written by a compute shader or as a
  // colour attachment. Each pass orders itself after the writes it reads with its own barriers.
  virtual void record(const FrameInputs& frame) = 0;

  // With MethodOptions::workCounters, once the frame recorded in `slot` has completed: adds what
  // its shaders counted of their work over all its lights (work_counters.hpp) to `counts`, under
  // the keys its header names. Methods that count nothing add nothing.
  virtual void addWorkCounts(uint32_t slot, std::map<std::string, double>& counts) const {
    (void)slot;
    (void)counts;
  }

  // Whether the method brings itself up to date when the scene's positions move (same triangles):
  // then positionsMoved() is called after SceneResources::updatePositions(); else (the default)
  // the renderer destroys the method first and makes it again on the moved scene.
  // MethodTraits::positionUpdate says which a method does.
  virtual bool updatesOnMove() const { return false; }
  // After the move, every frame completed, when updatesOnMove(): brings the method up to date and
  // returns true, or returns false where it cannot (the scene's adjacency buffers were made again,
  // SceneResources::adjacencyInPlace()): the renderer then makes it again.
  virtual bool positionsMoved() { return true; }

  // Bytes of every buffer and image the method uses, the shared scene resources it asks for
  // included (what it would cost alone).
  virtual uint64_t memoryBytes() const = 0;
};

}  // namespace sombra::gpu
