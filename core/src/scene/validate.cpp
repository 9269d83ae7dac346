#include "sombra/scene/validate.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstddef>

#include "sombra/util/error.hpp"

namespace sombra {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void validateGeometry(const Scene& scene) {
  if (scene.triangles.empty()) throw InputError(scene.name, "no triangles");
  for (size_t i = 0; i < scene.positions.size(); ++i) {
    const glm::vec3& p = scene.positions[i];
    if (!finite(p))
      throw InputError(scene.name, fmt::format("position {} is not finite ({}, {}, {})", i, p.x, p.y, p.z));
  }
  const size_t count = scene.positions.size();
  for (size_t t = 0; t < scene.triangles.size(); ++t) {
    const glm::uvec3& tri = scene.triangles[t];
    if (tri.x >= count || tri.y >= count || tri.z >= count)
      throw InputError(scene.name, fmt::format("triangle {} has index out of range ({}, {}, {}) with {} positions", t,
                                               tri.x, tri.y, tri.z, count));
  }
}

void validateMeshes(const Scene& scene) {
  uint64_t next = 0;
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const MeshRange& mesh = scene.meshes[m];
    if (mesh.firstTriangle != next)
      throw InputError(scene.name, fmt::format("mesh {} '{}' starts at triangle {}, expected {} (meshes must cover "
                                               "the triangles in order without gaps)",
                                               m, mesh.name, mesh.firstTriangle, next));
    next += mesh.triangleCount;
  }
  if (next != scene.triangles.size())
    throw InputError(scene.name,
                     fmt::format("meshes cover {} triangles, the scene has {}", next, scene.triangles.size()));
}

void validateView(const Scene& scene) {
  const glm::vec4& l = scene.light;
  if (!std::isfinite(l.x) || !std::isfinite(l.y) || !std::isfinite(l.z) || !std::isfinite(l.w))
    throw InputError(scene.name, fmt::format("light ({}, {}, {}, {}) is not finite", l.x, l.y, l.z, l.w));
  if (l == glm::vec4(0.0f)) throw InputError(scene.name, "light is all zero");

  const Camera& c = scene.camera;
  if (!finite(c.position) || !finite(c.direction) || !finite(c.up) || !std::isfinite(c.fovYDegrees))
    throw InputError(scene.name, "camera is not finite");
  if (c.direction == glm::vec3(0.0f)) throw InputError(scene.name, "camera direction is zero");
  if (glm::cross(c.direction, c.up) == glm::vec3(0.0f))
    throw InputError(scene.name, "camera up vector is zero or parallel to the view direction");
  if (!(c.fovYDegrees > 0.0f && c.fovYDegrees < 180.0f))
    throw InputError(scene.name, fmt::format("camera field of view {} is not in (0, 180) degrees", c.fovYDegrees));
}

}  // namespace

void validateScene(const Scene& scene) {
  validateGeometry(scene);
  validateMeshes(scene);
  validateView(scene);
}

}  // namespace sombra
