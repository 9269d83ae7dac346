#pragma once
// Appends procedural geometry to a Scene one mesh at a time, without per-triangle allocation
// once reserve() has been called.
#include <cstdint>
#include <glm/glm.hpp>
#include <string>

#include "sombra/scene/scene.hpp"

namespace sombra {

class SceneBuilder {
 public:
  explicit SceneBuilder(Scene& scene) : scene_(scene) {}

  // Reserves room for this many more vertices and triangles.
  void reserve(uint64_t vertices, uint64_t triangles);

  // Starts a new MeshRange; indices given to triangle() count from its first vertex.
  void beginMesh(std::string name, const glm::vec3& baseColor);

  // Adds a vertex, rounded to float.
  void vertex(const glm::dvec3& p) { scene_.positions.emplace_back(p); }

  // Adds a triangle of the current mesh; a, b, c must be vertices of that mesh.
  void triangle(uint32_t a, uint32_t b, uint32_t c) {
    scene_.triangles.emplace_back(base_ + a, base_ + b, base_ + c);
    ++scene_.meshes.back().triangleCount;
  }

  // Adds the quad a b c d (in order around it) as triangles a b c and a c d.
  void quad(uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    triangle(a, b, c);
    triangle(a, c, d);
  }

 private:
  Scene& scene_;
  uint32_t base_ = 0;
};

}  // namespace sombra
