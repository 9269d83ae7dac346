#pragma once
// The adjacency buffers bound for graphics pipelines whose shaders pull shadow-volume geometry
// from them by primitive ID (glsl/adjacency_pulling.glslh): set 0 holds edges, opposites, planes,
// vertices and sorted triangles; the push constants are VolumeConstants.
#include <glm/glm.hpp>

#include "adjacency_buffers.hpp"
#include "context.hpp"
#include "stencil/volume_constants.h"

namespace sombra::gpu {

using glsl::VolumeConstants;

class AdjacencyPulling {
 public:
  // `edges` holds a uvec4 (A, B, first opposite, opposite count) per edge instance or patch, like
  // adjacency.instances (which it may be); both must outlive this object. `stages` are the shader
  // stages that read the buffers and constants.
  AdjacencyPulling(const Context& context, const AdjacencyBuffers& adjacency, const Buffer& edges,
                   vk::ShaderStageFlags stages);

  vk::PipelineLayout layout() const { return *layout_; }
  // Binds the set and pushes `constants` for the graphics pipelines drawn next.
  void bind(vk::CommandBuffer cmd, const VolumeConstants& constants) const;

 private:
  vk::ShaderStageFlags stages_;
  vk::raii::DescriptorSetLayout setLayout_{nullptr};
  vk::raii::DescriptorPool pool_{nullptr};
  vk::raii::DescriptorSet set_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
};

}  // namespace sombra::gpu
