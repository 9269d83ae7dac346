// A triangle's shadow frustum (shadow_frustum.glslh) as ptsv's frusta buffer holds it, one per
// triangle, in the common subset of C++ and GLSL (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_GLSL_SHADOW_FRUSTUM_LAYOUT_H
#define SOMBRA_GPU_GLSL_SHADOW_FRUSTUM_LAYOUT_H

#include "sombra/util/glsl_subset.h"

SOMBRA_GLSL_BEGIN

struct Frustum {
  vec4 planes[4];
  vec4 outer;
  int side;  // lightSide(): +1, -1, or kOrientationUnknown for an unbounded frustum
};

#ifdef __cplusplus
static_assert(offsetof(Frustum, outer) == 64 && offsetof(Frustum, side) == 80 && sizeof(Frustum) == 96);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_GLSL_SHADOW_FRUSTUM_LAYOUT_H
