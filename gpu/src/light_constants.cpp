#include "light_constants.hpp"

#include <algorithm>
#include <cmath>

namespace sombra::gpu {

LightConstants lightConstants(const SceneResources& scene, const glm::vec4& local, const glm::vec4& world) {
  const float size = std::max({std::abs(local.x), std::abs(local.y), std::abs(local.z),
                               local.w * std::max(scene.coordinateScale(), 1e-30f)});
  int exponent = 0;
  std::frexp(size, &exponent);
  LightConstants c;
  // ldexp by a power of two is exact but for underflow (a w that far below the light's xyz, a
  // light at least 2^126 scene scales away, whose direction then differs by less than the
  // decisions' floor from w = 0's).
  c.light = glm::vec4(std::ldexp(local.x, -exponent), std::ldexp(local.y, -exponent), std::ldexp(local.z, -exponent),
                      std::ldexp(local.w, -exponent));
  c.lightWorld = world;
  c.frameOrigin = glm::vec4(glm::vec3(scene.frame().origin), 0.0f);
  return c;
}

}  // namespace sombra::gpu
