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
  // The move is exact where world - w origin is the local float: the product of two floats is exact
  // in long double, and TwoSum gives the difference with its rounding error.
  const glm::dvec3 origin = scene.frame().origin;
  bool exact = true;
  for (int k = 0; k < 3; ++k) {
    const long double a = world[k], b = -((long double)origin[k] * (long double)world.w);
    const long double sum = a + b, bv = sum - a, error = (a - (sum - bv)) + (b - bv);
    exact = exact && error == 0.0L && sum == (long double)local[k];
  }
  c.frameOrigin = glm::vec4(glm::vec3(origin), exact ? 0.0f : 1.01f * std::ldexp(1.0f, -24));
  return c;
}

}  // namespace sombra::gpu
