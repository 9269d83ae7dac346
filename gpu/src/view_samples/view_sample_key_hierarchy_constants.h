// The push constants of the Morton-keyed view-sample hierarchy's build (view_sample_key_*.comp.glsl,
// view_sample_key_hierarchy.hpp), in the common subset of C++ and GLSL (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_VIEW_SAMPLES_VIEW_SAMPLE_KEY_HIERARCHY_CONSTANTS_H
#define SOMBRA_GPU_VIEW_SAMPLES_VIEW_SAMPLE_KEY_HIERARCHY_CONSTANTS_H

#include "sombra/util/glsl_subset.h"

SOMBRA_GLSL_BEGIN

// Keys per block of the radix sort: one invocation counts and scatters one block, in order, so
// that each pass is stable.
SOMBRA_CONST uint kKeySortBlock = 256u;
// Bits of one radix digit, and the buckets of one.
SOMBRA_CONST uint kKeyDigitBits = 8u;
SOMBRA_CONST uint kKeyDigits = 256u;
// The slot image (view_sample_key_build.glslh): kTexelsPerKeySlot rgba32ui texels per cluster slot
// in rows of kKeySlotImageWidth.
SOMBRA_CONST uint kTexelsPerKeySlot = 4u;
SOMBRA_CONST uint kKeySlotImageWidth = 4096u;

SOMBRA_PUSH_CONSTANTS(KeyConstants)
  vec4 origin;   // the camera; w: DepthSlicing::near
  vec4 forward;  // unit view direction; w: DepthSlicing::inverseLogRatio
  uint sliceCount;
  uint capacity;  // cluster slots: the samples of the view
  uint shift;     // sort: the lowest bit of this pass's digit
  uint sortIn;    // sort: the half of keys[] and values[] this pass reads (0 or 1); place: the sorted one
  uint bitsX;     // bits of the tile's column, row and depth slice in a key
  uint bitsY;
  uint bitsSlice;
  uint topLevel;
  uint branching;
  float scale;  // the scene's largest absolute local coordinate
SOMBRA_END_PUSH_CONSTANTS(pc)

#ifdef __cplusplus
static_assert(offsetof(KeyConstants, sliceCount) == 32 && offsetof(KeyConstants, shift) == 40 &&
              offsetof(KeyConstants, bitsX) == 48 && offsetof(KeyConstants, topLevel) == 60 &&
              offsetof(KeyConstants, scale) == 68 && sizeof(KeyConstants) == 80);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_VIEW_SAMPLES_VIEW_SAMPLE_KEY_HIERARCHY_CONSTANTS_H
