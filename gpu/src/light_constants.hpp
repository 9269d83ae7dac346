#pragma once
// The light as the exact sample decisions need it (glsl/segment_decision.glslh): the local light
// scaled by a power of two so that its float arithmetic neither overflows nor loses it to
// underflow, the world light the exact predicates use, and the frame's origin that turns local
// corners into world ones.
#include <glm/glm.hpp>

#include "scene_resources.hpp"

namespace sombra::gpu {

struct LightConstants {
  glm::vec4 light;        // local, times 2^k: max(|xyz|, w * coordinateScale) in [1/2, 1)
  glm::vec4 lightWorld;   // as given
  // xyz: LocalFrame::origin (a float per axis); w: a bound on light's relative rounding per
  // coordinate, 0 where every coordinate moved into the frame exactly, else 1.01 ulp.
  glm::vec4 frameOrigin;
};

// `local` is `world` in the scene's frame (LocalFrame::toLocal), world the frame's light.
LightConstants lightConstants(const SceneResources& scene, const glm::vec4& local, const glm::vec4& world);

}  // namespace sombra::gpu
