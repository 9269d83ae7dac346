#include "staging.hpp"

#include <algorithm>
#include <array>

#include "scene_builder.hpp"
#include "sombra/scene/default_view.hpp"

namespace sombra {

glm::vec4 overheadLight(const Bounds& objects) {
  const glm::vec3 e = objects.extent();
  const glm::vec3 offset(0.2f * e.x, e.y + 0.5f * std::max(e.x, e.z), 0.3f * e.z);
  return glm::vec4(objects.center() + offset, 1.0f);
}

void addGround(Scene& scene, float groundY) {
  const Bounds objects = scene.bounds();
  const glm::dvec3 light(scene.light);
  glm::dvec2 lo(objects.min.x, objects.min.z), hi(objects.max.x, objects.max.z);
  // The shadow of a box from a point is inside the convex hull of its corners' shadows.
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p((corner & 1) ? objects.max.x : objects.min.x, (corner & 2) ? objects.max.y : objects.min.y,
                       (corner & 4) ? objects.max.z : objects.min.z);
    const double t = (light.y - groundY) / (light.y - p.y);
    const glm::dvec3 s = light + (p - light) * t;
    lo = glm::min(lo, glm::dvec2(s.x, s.z));
    hi = glm::max(hi, glm::dvec2(s.x, s.z));
  }
  const double margin = 0.25 * std::max(hi.x - lo.x, hi.y - lo.y);
  lo -= margin;
  hi += margin;

  appendGroundQuad(scene, lo, hi, groundY);
}

void appendGroundQuad(Scene& scene, const glm::dvec2& lo, const glm::dvec2& hi, float groundY) {
  SceneBuilder builder(scene);
  builder.beginMesh("ground", glm::vec3(0.8f));
  builder.vertex({lo.x, groundY, lo.y});
  builder.vertex({lo.x, groundY, hi.y});
  builder.vertex({hi.x, groundY, hi.y});
  builder.vertex({hi.x, groundY, lo.y});
  builder.triangle(0, 1, 2);
  builder.triangle(0, 2, 3);
}

void stageObjects(Scene& scene, float groundY) {
  const Bounds objects = scene.bounds();
  scene.light = overheadLight(objects);
  addGround(scene, groundY);
  // Framed on the objects, not the ground: the ground is sized for shadows and would shrink them.
  Bounds framed = objects;
  framed.extend(glm::vec3(objects.center().x, groundY, objects.center().z));
  scene.camera = defaultCamera(framed);
}

glm::vec3 paletteColor(uint64_t i) {
  static constexpr std::array<glm::vec3, 6> kPalette{glm::vec3(0.85f, 0.33f, 0.25f), glm::vec3(0.95f, 0.75f, 0.30f),
                                                     glm::vec3(0.35f, 0.70f, 0.40f), glm::vec3(0.30f, 0.55f, 0.85f),
                                                     glm::vec3(0.60f, 0.40f, 0.80f), glm::vec3(0.90f, 0.90f, 0.90f)};
  return kPalette[i % kPalette.size()];
}

}  // namespace sombra
