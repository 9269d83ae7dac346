// spheres:NxM and random-spheres:N (procedural.hpp).
#include <fmt/format.h>

#include <cmath>
#include <random>

#include "portable_random.hpp"
#include "procedural_layouts.hpp"
#include "scene_builder.hpp"
#include "staging.hpp"
#include "uv_sphere.hpp"

namespace sombra {
namespace {

constexpr double kGridSpacing = 3.0;
constexpr double kGridRadius = 1.0;
constexpr double kGridHeight = 1.5;

void reserveSpheres(Scene& scene, SceneBuilder& builder, const UnitSphere& sphere, uint64_t count) {
  builder.reserve(count * sphere.vertices.size() + 4, count * sphere.triangles.size() + 2);
  scene.meshes.reserve(count + 1);
}

}  // namespace

void appendSphereGrid(SceneBuilder& builder, Scene& scene, uint32_t columns, uint32_t rows, uint32_t segments) {
  const UnitSphere sphere = makeUnitSphere(segments);
  reserveSpheres(scene, builder, sphere, uint64_t{columns} * rows);
  for (uint32_t i = 0; i < columns; ++i) {
    for (uint32_t j = 0; j < rows; ++j) {
      const glm::dvec3 center(kGridSpacing * (i - 0.5 * (columns - 1)), kGridHeight,
                              kGridSpacing * (j - 0.5 * (rows - 1)));
      appendSphere(builder, sphere, center, kGridRadius, fmt::format("sphere {},{}", i, j), paletteColor(i + j));
    }
  }
}

Scene makeSphereGrid(uint32_t columns, uint32_t rows, uint32_t segments) {
  Scene scene;
  SceneBuilder builder(scene);
  appendSphereGrid(builder, scene, columns, rows, segments);
  stageObjects(scene, 0.0f);
  return scene;
}

Scene makeRandomSpheres(uint32_t count, uint32_t segments) {
  Scene scene;
  SceneBuilder builder(scene);
  const UnitSphere sphere = makeUnitSphere(segments);
  reserveSpheres(scene, builder, sphere, count);
  std::mt19937 rng(20210u + count);
  const double width = kGridSpacing * std::sqrt(static_cast<double>(count));
  for (uint32_t i = 0; i < count; ++i) {
    // Draws in a fixed order (evaluation order of arguments is unspecified in C++).
    const double radius = uniform(rng, 0.5, 1.5);
    const double x = uniform(rng, -0.5 * width, 0.5 * width);
    const double z = uniform(rng, -0.5 * width, 0.5 * width);
    const double lift = uniform(rng, 0.25, 0.25 + 0.25 * width);
    appendSphere(builder, sphere, glm::dvec3(x, radius + lift, z), radius, fmt::format("sphere {}", i),
                 paletteColor(i));
  }
  stageObjects(scene, 0.0f);
  return scene;
}

}  // namespace sombra
