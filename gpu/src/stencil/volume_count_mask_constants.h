// volume_count_mask.comp.glsl's push constants (the float counter's mask), in the common subset
// of C++ and GLSL (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_STENCIL_VOLUME_COUNT_MASK_CONSTANTS_H
#define SOMBRA_GPU_STENCIL_VOLUME_COUNT_MASK_CONSTANTS_H

#include "sombra/util/glsl_subset.h"

SOMBRA_GLSL_BEGIN

SOMBRA_PUSH_CONSTANTS(MaskParameters)
  uint maskLayer;
  uint addCameraCount;  // the float mask stage under z-pass
SOMBRA_END_PUSH_CONSTANTS(pc)

#ifdef __cplusplus
static_assert(offsetof(MaskParameters, addCameraCount) == 4 && sizeof(MaskParameters) == 8);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_STENCIL_VOLUME_COUNT_MASK_CONSTANTS_H
