#include "scene_builder.hpp"

#include <utility>

namespace sombra {

void SceneBuilder::reserve(uint64_t vertices, uint64_t triangles) {
  scene_.positions.reserve(scene_.positions.size() + vertices);
  scene_.triangles.reserve(scene_.triangles.size() + triangles);
}

void SceneBuilder::beginMesh(std::string name, const glm::vec3& baseColor) {
  base_ = static_cast<uint32_t>(scene_.positions.size());
  MeshRange mesh;
  mesh.name = std::move(name);
  mesh.firstTriangle = static_cast<uint32_t>(scene_.triangles.size());
  mesh.baseColor = baseColor;
  scene_.meshes.push_back(std::move(mesh));
}

}  // namespace sombra
