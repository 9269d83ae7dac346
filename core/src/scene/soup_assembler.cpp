#include "soup_assembler.hpp"

#include <limits>
#include <utility>

#include "polygon_triangulation.hpp"
#include "sombra/util/error.hpp"

namespace sombra {

SoupAssembler::SoupAssembler(const std::string& path, Scene& scene) : path_(path), scene_(scene) { scene_.name = path; }

void SoupAssembler::beginMesh(std::string name, const glm::vec3& baseColor) {
  if (!scene_.meshes.empty() && scene_.meshes.back().triangleCount == 0) scene_.meshes.pop_back();
  MeshRange mesh;
  mesh.name = std::move(name);
  mesh.firstTriangle = static_cast<uint32_t>(scene_.triangles.size());
  mesh.baseColor = baseColor;
  scene_.meshes.push_back(std::move(mesh));
}

void SoupAssembler::polygon(const std::vector<uint32_t>& corners) {
  if (corners.size() < 3) return;
  if (corners.size() == 3) {
    triangle(corners[0], corners[1], corners[2]);
    return;
  }
  points_.clear();
  for (uint32_t c : corners) points_.emplace_back(scene_.positions[c]);
  local_.clear();
  triangulatePolygon(points_, local_);
  for (const glm::uvec3& t : local_) triangle(corners[t.x], corners[t.y], corners[t.z]);
}

void SoupAssembler::finish() {
  if (!scene_.meshes.empty() && scene_.meshes.back().triangleCount == 0) scene_.meshes.pop_back();
  if (scene_.triangles.empty()) throw InputError(path_, "no triangles");
  if (scene_.triangles.size() > std::numeric_limits<uint32_t>::max() ||
      scene_.positions.size() > std::numeric_limits<uint32_t>::max())
    throw InputError(path_, "more than 2^32 - 1 vertices or triangles");
}

}  // namespace sombra
