#pragma once
// The volume of a silhouette computed on the GPU (cssv, hssv): side quads pulled from encoded
// silhouette copies, and caps straight from the triangles' facings, so that no vertex data is
// written per frame (a few bytes per silhouette edge instead of 96, and the dragon's worst case
// fits maxStorageBufferRange).
#include <cstdint>

#include "adjacency_buffers.hpp"
#include "stencil/shadow_volume_pass.hpp"

namespace sombra::gpu {

class SilhouetteVolume {
 public:
  // `volumes` and `adjacency` must outlive this object.
  SilhouetteVolume(const Context& context, const ShadowVolumePass& volumes, const AdjacencyBuffers& adjacency);

  // What a silhouette shader writes: one uint per side copy, instance << 1 | (multiplicity < 0),
  // |multiplicity| copies per silhouette edge instance (room for every opposite vertex), each
  // adding verticesPerCopy() to the vertexCount of the VkDrawIndirectCommand at offset 0 of
  // command(), whose value / verticesPerCopy() is the index of the next free copy.
  const Buffer& copies() const { return copies_; }
  const Buffer& command() const { return command_; }
  // A directional light's side quads are triangles: both far corners are its point at infinity.
  static uint32_t verticesPerCopy(const glm::vec4& light) { return light.w == 0.0f ? 3u : 6u; }

  // Resets the command once the previous frame's draw has read it; afterwards compute shaders may
  // append copies.
  void recordReset(vk::CommandBuffer cmd) const;
  // After the silhouette shaders for frame.light: the pass's counting of the sides (stage
  // "sides"), under z-fail the caps (stage "caps"), and the mask.
  void record(const FrameInputs& frame) const;

  uint64_t memoryBytes() const { return copies_.size + command_.size; }

 private:
  struct Pipeline {
    vk::raii::PipelineLayout layout{nullptr};
    VolumePipeline pipeline;
  };
  Pipeline pipeline(const Context& context, const std::vector<uint32_t>& vertexShader) const;

  const ShadowVolumePass& volumes_;
  const AdjacencyBuffers& adjacency_;
  Buffer copies_;
  Buffer command_;
  vk::raii::DescriptorSetLayout setLayout_{nullptr};
  vk::raii::DescriptorPool pool_{nullptr};
  vk::raii::DescriptorSet set_{nullptr};
  Pipeline sides_;
  Pipeline caps_;
};

}  // namespace sombra::gpu
