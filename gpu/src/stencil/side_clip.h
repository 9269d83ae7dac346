// The box the shadow-volume sides are clipped to (glsl/side_clip.glslh; ShadowVolumePass::sideClip
// says which), a member of the sides' push constants at a 16-byte offset: low.xyz and high.xyz
// bound it, the bits of low.w (a uint) name the faces that clip, 1 << axis the lower and
// 8 << axis the upper one; a finite point's distance to a clipping plane is raised to at least
// high.w. All zero (SideClip{}): none clips. In the common subset of C++ and GLSL
// (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_STENCIL_SIDE_CLIP_H
#define SOMBRA_GPU_STENCIL_SIDE_CLIP_H

#include "sombra/util/glsl_subset.h"

SOMBRA_GLSL_BEGIN

struct SideClip {
  vec4 low;
  vec4 high;
};

#ifdef __cplusplus
static_assert(offsetof(SideClip, high) == 16 && sizeof(SideClip) == 32);
#endif

SOMBRA_GLSL_END

#ifdef __cplusplus
namespace sombra::gpu {
using glsl::SideClip;
}  // namespace sombra::gpu
#endif

#endif  // SOMBRA_GPU_STENCIL_SIDE_CLIP_H
