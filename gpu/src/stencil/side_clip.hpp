#pragma once
// The box the shadow-volume sides are clipped to (glsl/side_clip.glslh; ShadowVolumePass::sideClip
// says which), pushed at a 16-byte offset: low.xyz and high.xyz bound it, the bits of low.w (a
// uint) name the faces that clip, 1 << axis the lower and 8 << axis the upper one. All zero: none
// clips.
#include <glm/glm.hpp>

namespace sombra::gpu {

struct SideClip {
  glm::vec4 low{0.0f};
  glm::vec4 high{0.0f};
};

}  // namespace sombra::gpu
