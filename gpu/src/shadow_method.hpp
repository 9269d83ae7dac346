#pragma once
// What every GPU shadow method does after the G-buffer pass of a frame.
#include <cstdint>
#include <map>
#include <string>

#include "gbuffer/gbuffer_pass.hpp"
#include "sombra/gpu/renderer.hpp"
#include "stage_timer.hpp"
#include "view.hpp"

namespace sombra::gpu {

class ShadowMethod {
 public:
  virtual ~ShadowMethod() = default;

  // Host work for the frame about to be recorded in `slot`, whose previous frame has completed
  // (cpusv: silhouette extraction and upload). Adds its CPU times in ms to `cpuMs`.
  virtual void prepare(uint32_t slot, std::map<std::string, double>& cpuMs) {
    (void)slot;
    (void)cpuMs;
  }

  // Records the method's stages for the frame seen through `view`, each followed by
  // timer.mark(). On entry the G-buffer is as GBufferPass::record() leaves it; on exit the mask
  // (GENERAL) is written by a compute shader or as a colour attachment.
  virtual void record(vk::CommandBuffer cmd, uint32_t slot, StageTimer& timer, const ViewConstants& view) = 0;

  // Bytes of every buffer and image the method owns.
  virtual uint64_t memoryBytes() const = 0;
};

}  // namespace sombra::gpu
