#include "uv_sphere.hpp"

#include <cmath>
#include <numbers>
#include <utility>

namespace sombra {

UnitSphere makeUnitSphere(uint32_t segments) {
  const uint32_t rings = segments / 2;
  UnitSphere sphere;
  sphere.vertices.reserve(2 + size_t{rings - 1} * segments);
  sphere.triangles.reserve(size_t{segments} * (segments - 2));

  // Vertex (ring i, longitude j) for 1 <= i < rings; the seam is shared (j wraps), so the sphere
  // is closed without welding.
  sphere.vertices.emplace_back(0.0, 1.0, 0.0);
  for (uint32_t i = 1; i < rings; ++i) {
    const double polar = std::numbers::pi * i / rings;
    for (uint32_t j = 0; j < segments; ++j) {
      const double azimuth = 2.0 * std::numbers::pi * j / segments;
      sphere.vertices.emplace_back(std::sin(polar) * std::cos(azimuth), std::cos(polar),
                                   std::sin(polar) * std::sin(azimuth));
    }
  }
  const uint32_t bottom = static_cast<uint32_t>(sphere.vertices.size());
  sphere.vertices.emplace_back(0.0, -1.0, 0.0);

  auto ringVertex = [&](uint32_t i, uint32_t j) { return 1 + (i - 1) * segments + j % segments; };
  for (uint32_t j = 0; j < segments; ++j) sphere.triangles.emplace_back(0, ringVertex(1, j + 1), ringVertex(1, j));
  for (uint32_t i = 1; i + 1 < rings; ++i) {
    for (uint32_t j = 0; j < segments; ++j) {
      const uint32_t a = ringVertex(i, j), b = ringVertex(i, j + 1);
      const uint32_t c = ringVertex(i + 1, j), d = ringVertex(i + 1, j + 1);
      sphere.triangles.emplace_back(a, b, c);
      sphere.triangles.emplace_back(b, d, c);
    }
  }
  for (uint32_t j = 0; j < segments; ++j)
    sphere.triangles.emplace_back(ringVertex(rings - 1, j), ringVertex(rings - 1, j + 1), bottom);
  return sphere;
}

void appendSphere(SceneBuilder& builder, const UnitSphere& sphere, const glm::dvec3& center, double radius,
                  std::string name, const glm::vec3& baseColor) {
  builder.beginMesh(std::move(name), baseColor);
  for (const auto& v : sphere.vertices) builder.vertex(center + radius * v);
  for (const auto& t : sphere.triangles) builder.triangle(t.x, t.y, t.z);
}

}  // namespace sombra
