// The push constants of the graphics shaders that pull shadow-volume geometry from the adjacency
// buffers (glsl/adjacency_pulling.glslh, bound by AdjacencyPulling), in the common subset of C++
// and GLSL (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_STENCIL_VOLUME_CONSTANTS_H
#define SOMBRA_GPU_STENCIL_VOLUME_CONSTANTS_H

#include "stencil/side_clip.h"

SOMBRA_GLSL_BEGIN

SOMBRA_PUSH_CONSTANTS(VolumeConstants)
  mat4 viewProjection;
  vec4 light;
  uint darkCaps;  // geometry caps (geometry_caps.geom.glsl): 0 light caps, 1 dark caps
  float framebufferWidth;  // pixels, for shaders that compute depths from gl_FragCoord
  float framebufferHeight;
  SideClip clip;  // the sides' (ShadowVolumePass::sideClip); the caps' shaders ignore it
SOMBRA_END_PUSH_CONSTANTS(pc)

#ifdef __cplusplus
static_assert(offsetof(VolumeConstants, light) == 64 && offsetof(VolumeConstants, darkCaps) == 80 &&
              offsetof(VolumeConstants, framebufferWidth) == 84 && offsetof(VolumeConstants, framebufferHeight) == 88 &&
              offsetof(VolumeConstants, clip) == 96 && sizeof(VolumeConstants) == 128);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_STENCIL_VOLUME_CONSTANTS_H
