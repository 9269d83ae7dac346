// The push constants of SilhouetteVolume's pipelines, silhouette_sides.vert.glsl and
// triangle_caps.vert.glsl, in the common subset of C++ and GLSL (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_STENCIL_SILHOUETTE_VOLUME_CONSTANTS_H
#define SOMBRA_GPU_STENCIL_SILHOUETTE_VOLUME_CONSTANTS_H

#include "stencil/side_clip.h"

SOMBRA_GLSL_BEGIN

SOMBRA_PUSH_CONSTANTS(SilhouetteVolumeConstants)
  mat4 viewProjection;
  vec4 light;
  uint mode;      // sides: vertices per copy, 6 (point light) or 3 (directional); caps: 1 for the dark caps
  SideClip clip;  // sides only
SOMBRA_END_PUSH_CONSTANTS(pc)

#ifdef __cplusplus
static_assert(offsetof(SilhouetteVolumeConstants, light) == 64 && offsetof(SilhouetteVolumeConstants, mode) == 80 &&
              offsetof(SilhouetteVolumeConstants, clip) == 96 && sizeof(SilhouetteVolumeConstants) == 128);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_STENCIL_SILHOUETTE_VOLUME_CONSTANTS_H
