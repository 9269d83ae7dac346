#pragma once
// Counts the pixels each light's mask leaves in doubt (mask_values.glslh) on the GPU, per frame
// slot, so that a frame's count is known without reading its mask back: what the benchmark path
// (Renderer::renderPath) reports as "redecided_pixels", the pixels render() would re-decide.
#include <cstdint>
#include <vector>

#include "compute_stage.hpp"
#include "gbuffer/gbuffer_pass.hpp"

namespace sombra::gpu {

class DoubtCounter {
 public:
  // `gbuffer` must outlive this object.
  DoubtCounter(const Context& context, const GBufferPass& gbuffer);

  // Zeroes the slot's counts (its previous frame has completed) and records the count over every
  // mask layer; the mask is written before (compute shader or colour attachment) and stays in GENERAL.
  void record(vk::CommandBuffer cmd, uint32_t slot) const;
  // The slot's count per layer, once its frame has completed.
  std::vector<uint32_t> counts(uint32_t slot) const;
  uint64_t memoryBytes() const { return counts_.size; }

 private:
  const GBufferPass& gbuffer_;
  Buffer counts_;  // kFramesInFlight x lightCount, host visible
  ComputeBindings bindings_;
  SharedPipeline pipeline_{nullptr};
};

}  // namespace sombra::gpu
