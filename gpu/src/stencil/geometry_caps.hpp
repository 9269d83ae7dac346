#pragma once
// Light and dark caps drawn by a geometry shader over the triangles (Ch. 5.2: "a separate shader
// to render front and back caps"): one point per triangle, the caps of triangle_caps.vert.glsl.
#include <cstdint>

#include "frame_inputs.hpp"
#include "stencil/adjacency_pulling.hpp"
#include "stencil/shadow_volume_pass.hpp"

namespace sombra::gpu {

class GeometryCaps {
 public:
  // `volumes` and `pulling` must outlive this object; `pulling`'s stages include the geometry
  // stage, and the device must have geometryShader (the caller checks, naming its method).
  GeometryCaps(const ShadowVolumePass& volumes, const AdjacencyPulling& pulling,
               uint32_t triangleCount);

  // One rendering instance: with `darkCaps` and a point light (constants.light.w != 0) the dark
  // caps, then the light caps with the pass's cap bias; followed by stage "caps".
  void record(const FrameInputs& frame, VolumeConstants constants, bool darkCaps) const;

 private:
  const ShadowVolumePass& volumes_;
  const AdjacencyPulling& pulling_;
  uint32_t triangleCount_;
  VolumePipeline pipeline_;
};

}  // namespace sombra::gpu
