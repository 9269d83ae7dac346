#pragma once
// Per triangle and light, the exact side of the triangle's plane the light lies on
// (glsl/segment_decision.glslh's lightSide(): +1, -1, 0 in the plane or degenerate, 2 unknown), in
// a storage buffer of one int per triangle: computed by one pass per light for the methods that
// test candidate triangles per sample (mtsv, dpm, ofts, rt).
#include "compute_stage.hpp"
#include "light_constants.hpp"
#include "scene_resources.hpp"

namespace sombra::gpu {

class LightSides {
 public:
  // For `scene`'s triangles; both must outlive it.
  LightSides(const Context& context, const SceneResources& scene);

  // Records the pass for `light`, ordered after earlier reads of the buffer by `readers`; on exit
  // the sides are visible to those stages.
  void record(vk::CommandBuffer cmd, const LightConstants& light,
              vk::PipelineStageFlags2 readers = vk::PipelineStageFlagBits2::eComputeShader) const;

  const Buffer& sides() const { return sides_; }
  uint64_t memoryBytes() const { return sides_.size; }

 private:
  uint32_t triangleCount_;
  Buffer sides_;
  ComputeStage stage_;
};

}  // namespace sombra::gpu
