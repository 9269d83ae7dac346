#include "stencil/geometry_caps.hpp"

#include "shaders.hpp"
#include "sombra/gpu/stages.hpp"

namespace sombra::gpu {

GeometryCaps::GeometryCaps(const ShadowVolumePass& volumes, const AdjacencyPulling& pulling,
                           uint32_t triangleCount)
    : volumes_(volumes), pulling_(pulling), triangleCount_(triangleCount) {
  VolumePipelineShaders shaders;
  shaders.stages = {{vk::ShaderStageFlagBits::eVertex, &shader_vertex_pulling_vert()},
                    {vk::ShaderStageFlagBits::eGeometry, &shader_geometry_caps_geom()}};
  shaders.topology = vk::PrimitiveTopology::ePointList;
  pipeline_ = volumes.createPipeline(pulling.layout(), shaders);
}

void GeometryCaps::record(const FrameInputs& frame, VolumeConstants constants, bool darkCaps) const {
  const vk::CommandBuffer cmd = frame.cmd;
  volumes_.beginVolumes(cmd, 0.0f, 0.0f);
  volumes_.bind(cmd, pipeline_);
  if (triangleCount_ > 0) {
    if (darkCaps && constants.light.w != 0.0f) {
      constants.darkCaps = 1;
      pulling_.bind(cmd, constants);
      cmd.draw(triangleCount_, 1, 0, 0);
    }
    constants.darkCaps = 0;
    pulling_.bind(cmd, constants);
    cmd.setDepthBias(ShadowVolumePass::capBiasConstant(), 0.0f, ShadowVolumePass::capBiasSlope());
    cmd.draw(triangleCount_, 1, 0, 0);
  }
  volumes_.endVolumes(cmd);
  frame.mark(stage::kCaps);
}

}  // namespace sombra::gpu
