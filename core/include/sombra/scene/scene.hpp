#pragma once
// A scene is one world-space triangle soup: positions as stored (not welded), triangles indexing
// them, and per-mesh ranges of triangles. It also carries a default light and camera.
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace sombra {

struct NodeAnimation;  // node_animation.hpp

struct Bounds {
  glm::vec3 min{std::numeric_limits<float>::infinity()};
  glm::vec3 max{-std::numeric_limits<float>::infinity()};

  void extend(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  bool empty() const { return min.x > max.x; }
  glm::vec3 center() const { return 0.5f * (min + max); }
  glm::vec3 extent() const { return max - min; }
  float diagonal() const { return glm::length(extent()); }
};

// Pinhole camera. `direction` need not be normalized; `up` must not be parallel to it.
struct Camera {
  glm::vec3 position{0.0f, 0.0f, 5.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovYDegrees = 50.0f;
};

struct MeshRange {
  std::string name;
  uint32_t firstTriangle = 0;
  uint32_t triangleCount = 0;
  glm::vec3 baseColor{0.8f};
};

struct Scene {
  std::string name;                   // file path or procedural spec it was made from
  std::vector<glm::vec3> positions;   // world space, finite
  std::vector<glm::uvec3> triangles;  // every index < positions.size()
  std::vector<MeshRange> meshes;      // cover triangles in order, without gaps
  glm::vec4 light{0.0f, 10.0f, 0.0f, 1.0f};  // homogeneous: w = 1 point light, w = 0 direction to it
  Camera camera;
  // An imported file's node animation (node_animation.hpp), shared by copies; null for a file
  // without one and for every other scene. `positions` are then its pose at time 0.
  std::shared_ptr<const NodeAnimation> nodeAnimation;

  Bounds bounds() const {
    Bounds b;
    for (const auto& p : positions) b.extend(p);
    return b;
  }
};

}  // namespace sombra
