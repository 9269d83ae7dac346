// The push constants of every light-grid shader (light_grid.glslh, light_grids/light_grid.hpp:
// lightGridFrame()), 128 bytes, in the common subset of C++ and GLSL (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_GLSL_LIGHT_GRID_FRAME_H
#define SOMBRA_GPU_GLSL_LIGHT_GRID_FRAME_H

#include "glsl/light_constants.h"

SOMBRA_GLSL_BEGIN

SOMBRA_PUSH_CONSTANTS(LightGridFrame)
  SOMBRA_LIGHT_CONSTANTS
  vec4 origin;  // xyz: the light's position, or C for the orthographic face
  vec4 axisS;   // directional: S and, in w, 1 / h
  vec4 axisT;   // directional: T; w: the rounding of ofts' light depths (certainlyBeyond())
  uint size;    // texels per side of a face
  uint faceCount;
  uint capacity;  // dpm: nodes of the lists; ofts: nodes of the pool
  uint triangleCount;
  uint maskLayer;
  float errorW;
  float margin;  // texel coordinates: every list holds the triangles within this of its texel
  uint faces;    // the faces to cover (bit f: face f)
SOMBRA_END_PUSH_CONSTANTS(pc)

#ifdef __cplusplus
static_assert(offsetof(LightGridFrame, origin) == 48 && offsetof(LightGridFrame, axisS) == 64 &&
              offsetof(LightGridFrame, axisT) == 80 && offsetof(LightGridFrame, size) == 96 &&
              offsetof(LightGridFrame, faceCount) == 100 && offsetof(LightGridFrame, capacity) == 104 &&
              offsetof(LightGridFrame, triangleCount) == 108 && offsetof(LightGridFrame, maskLayer) == 112 &&
              offsetof(LightGridFrame, errorW) == 116 && offsetof(LightGridFrame, margin) == 120 &&
              offsetof(LightGridFrame, faces) == 124 && sizeof(LightGridFrame) == 128);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_GLSL_LIGHT_GRID_FRAME_H
