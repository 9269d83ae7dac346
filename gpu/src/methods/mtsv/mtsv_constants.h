// mtsv_traverse.comp.glsl's push constants, in the common subset of C++ and GLSL
// (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_METHODS_MTSV_MTSV_CONSTANTS_H
#define SOMBRA_GPU_METHODS_MTSV_MTSV_CONSTANTS_H

#include "glsl/light_constants.h"

SOMBRA_GLSL_BEGIN

SOMBRA_CONST uint kNoTriangle = 0xffffffffu;  // an unused slot of a leaf
// The tree's images (mtsv_traverse.comp.glsl): node n's ball at x = n % kBallsPerImageRow, y = n /
// kBallsPerImageRow; leaf slot i's corner k at x = 3 (i % kSlotsPerImageRow) + k, y = i /
// kSlotsPerImageRow.
SOMBRA_CONST uint kBallsPerImageRow = 1024u;
SOMBRA_CONST uint kSlotsPerImageRow = 1024u;

SOMBRA_PUSH_CONSTANTS(MtsvConstants)
  SOMBRA_LIGHT_CONSTANTS
  uint leafBase;
  uint leafSize;  // triangle slots per leaf
  uint maskLayer;
  float margin;  // world units: a bound on the rounding of clearance()
SOMBRA_END_PUSH_CONSTANTS(pc)

#ifdef __cplusplus
static_assert(offsetof(MtsvConstants, leafBase) == 48 && offsetof(MtsvConstants, leafSize) == 52 &&
              offsetof(MtsvConstants, maskLayer) == 56 && offsetof(MtsvConstants, margin) == 60 &&
              sizeof(MtsvConstants) == 64);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_METHODS_MTSV_MTSV_CONSTANTS_H
