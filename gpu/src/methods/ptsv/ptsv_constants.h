// The push constants of ptsv's shaders (ptsv_common.glslh), in the common subset of C++ and GLSL
// (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_METHODS_PTSV_PTSV_CONSTANTS_H
#define SOMBRA_GPU_METHODS_PTSV_PTSV_CONSTANTS_H

#include "glsl/light_constants.h"

SOMBRA_GLSL_BEGIN

// The most levels a hierarchy may have: the depth of the traversal's stack.
SOMBRA_CONST int kPtsvMaxLevels = 24;
// The frustum image (ptsv_frustum_image.glslh): kTexelsPerFrustum rgba32ui texels per triangle in
// rows of kFrustumImageWidth.
SOMBRA_CONST uint kFrustumImageWidth = 4096u;
SOMBRA_CONST uint kTexelsPerFrustum = 5u;

SOMBRA_PUSH_CONSTANTS(PtsvConstants)
  SOMBRA_LIGHT_CONSTANTS
  uint level;  // traversal: the level of the queued cells
  uint topLevel;
  uint triangleCount;
  uint capacity;  // pairs per queue
  uint inQueue;   // traversal: the queue it reads; it appends to the other
  uint branching;
  uint maskLayer;
  uint doubtOffset;  // the first word of the doubt bits in marks[]
  float scale;       // the scene's largest absolute local coordinate
SOMBRA_END_PUSH_CONSTANTS(pc)

#ifdef __cplusplus
static_assert(offsetof(PtsvConstants, level) == 48 && offsetof(PtsvConstants, topLevel) == 52 &&
              offsetof(PtsvConstants, triangleCount) == 56 && offsetof(PtsvConstants, capacity) == 60 &&
              offsetof(PtsvConstants, inQueue) == 64 && offsetof(PtsvConstants, branching) == 68 &&
              offsetof(PtsvConstants, maskLayer) == 72 && offsetof(PtsvConstants, doubtOffset) == 76 &&
              offsetof(PtsvConstants, scale) == 80 && sizeof(PtsvConstants) == 96);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_METHODS_PTSV_PTSV_CONSTANTS_H
