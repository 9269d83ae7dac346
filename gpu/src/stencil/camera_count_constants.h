// camera_count.comp.glsl's push constants, in the common subset of C++ and GLSL
// (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_STENCIL_CAMERA_COUNT_CONSTANTS_H
#define SOMBRA_GPU_STENCIL_CAMERA_COUNT_CONSTANTS_H

#include "sombra/util/glsl_subset.h"

SOMBRA_GLSL_BEGIN

SOMBRA_PUSH_CONSTANTS(CountParameters)
  vec4 light;
  vec4 camera;  // w = 1
  uint triangles;
  uint finish;  // 1: the one invocation that turns the count into the increments' draw
SOMBRA_END_PUSH_CONSTANTS(pc)

#ifdef __cplusplus
static_assert(offsetof(CountParameters, camera) == 16 && offsetof(CountParameters, triangles) == 32 &&
              offsetof(CountParameters, finish) == 36 && sizeof(CountParameters) == 48);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_STENCIL_CAMERA_COUNT_CONSTANTS_H
