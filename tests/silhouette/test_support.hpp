#pragma once
// Scenes and lights shared by the silhouette and shadow-volume tests. Lights come from fixed seeds;
// the degenerate ones sit exactly (as computed in float) where plane tests round to either side.
#include <cctype>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "sombra/scene/load.hpp"
#include "sombra/scene/procedural.hpp"
#include "sombra/topology/adjacency.hpp"

namespace sombra::test {

// A procedural spec as is, or a path under SOMBRA_SCENES_DIR.
inline std::string sceneSpec(const std::string& name) {
  return isProceduralSpec(name) ? name : std::string(SOMBRA_SCENES_DIR) + "/" + name;
}
inline bool sceneAvailable(const std::string& name) {
  return isProceduralSpec(name) || std::filesystem::exists(sceneSpec(name));
}

// A test-name suffix for a scene: its file name without extension, or the spec, in [A-Za-z0-9_].
inline std::string testNameOf(const std::string& name) {
  std::string stem = isProceduralSpec(name) ? name : std::filesystem::path(name).stem().string();
  for (char& ch : stem)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return stem;
}

// A scene and its adjacency; GTEST_SKIP() in the caller when !sceneAvailable(name).
struct LoadedScene {
  Scene scene;
  EdgeAdjacency adjacency;
};
inline LoadedScene loadWithAdjacency(const std::string& name, uint32_t maxOpposite = 2) {
  LoadedScene s;
  s.scene = loadScene(sceneSpec(name));
  s.adjacency = buildAdjacency(s.scene, AdjacencyOptions{maxOpposite});
  return s;
}

// Triangle scene built by hand, named "hand".
inline Scene handScene(std::vector<glm::vec3> positions, std::vector<glm::uvec3> triangles) {
  Scene scene;
  scene.name = "hand";
  scene.positions = std::move(positions);
  scene.triangles = std::move(triangles);
  scene.meshes.push_back({"hand", 0, static_cast<uint32_t>(scene.triangles.size()), glm::vec3(0.8f)});
  return scene;
}

class LightGenerator {
 public:
  LightGenerator(const EdgeAdjacency& adjacency, const Bounds& bounds, uint32_t seed)
      : adj_(adjacency), bounds_(bounds), rng_(seed) {
    for (uint32_t t = 0; t < adj_.windingSign.size(); ++t)
      if (adj_.windingSign[t] != 0) triangles_.push_back(t);
  }

  // Point light uniform in the bounds grown by half their diagonal on every side.
  glm::vec4 randomPoint() {
    const glm::vec3 margin(0.5f * bounds_.diagonal());
    const glm::vec3 lo = bounds_.min - margin, hi = bounds_.max + margin;
    return glm::vec4(uniform(lo.x, hi.x), uniform(lo.y, hi.y), uniform(lo.z, hi.z), 1.0f);
  }
  glm::vec4 randomDirectional() {
    glm::vec3 d;
    do d = glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    while (glm::length(d) > 1.0f || glm::length(d) < 1e-3f);
    return glm::vec4(d, 0.0f);
  }
  // P0 + a (P1 - P0) + b (P2 - P0) in float for a random triangle, a and b in [-2, 3).
  glm::vec4 onTrianglePlane() {
    const auto [p0, e1, e2] = randomTriangleFrame();
    return glm::vec4(p0 + uniform(-2, 3) * e1 + uniform(-2, 3) * e2, 1.0f);
  }
  // onTrianglePlane() moved by one ulp in one coordinate.
  glm::vec4 nearTrianglePlane() {
    glm::vec4 l = onTrianglePlane();
    const int c = static_cast<int>(rng_() % 3);
    l[c] = std::nextafter(l[c], (rng_() & 1) ? INFINITY : -INFINITY);
    return l;
  }
  glm::vec4 onVertex() {
    const glm::uvec3& s = adj_.sortedTriangles[randomTriangle()];
    return glm::vec4(adj_.vertices[s[rng_() % 3]], 1.0f);
  }
  glm::vec4 onEdgeMidpoint() {
    const glm::uvec3& s = adj_.sortedTriangles[randomTriangle()];
    const int k = static_cast<int>(rng_() % 3);
    return glm::vec4(0.5f * (adj_.vertices[s[k]] + adj_.vertices[s[(k + 1) % 3]]), 1.0f);
  }
  // Direction a e1 + b e2 within a random triangle's plane.
  glm::vec4 directionalInTrianglePlane() {
    const auto [p0, e1, e2] = randomTriangleFrame();
    glm::vec3 d(0.0f);
    while (d == glm::vec3(0.0f)) d = uniform(-1, 1) * e1 + uniform(-1, 1) * e2;
    return glm::vec4(d, 0.0f);
  }

  // `perKind` lights of each kind above, in a fixed interleaved order.
  std::vector<glm::vec4> mixed(size_t perKind) {
    std::vector<glm::vec4> lights;
    for (size_t i = 0; i < perKind; ++i) {
      lights.push_back(randomPoint());
      lights.push_back(randomDirectional());
      lights.push_back(onTrianglePlane());
      lights.push_back(nearTrianglePlane());
      lights.push_back(onVertex());
      lights.push_back(onEdgeMidpoint());
      lights.push_back(directionalInTrianglePlane());
    }
    return lights;
  }

 private:
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng_); }
  uint32_t randomTriangle() { return triangles_[rng_() % triangles_.size()]; }
  struct Frame {
    glm::vec3 p0, e1, e2;
  };
  Frame randomTriangleFrame() {
    const glm::uvec3& s = adj_.sortedTriangles[randomTriangle()];
    const glm::vec3 p0 = adj_.vertices[s.x];
    return {p0, adj_.vertices[s.y] - p0, adj_.vertices[s.z] - p0};
  }

  const EdgeAdjacency& adj_;
  Bounds bounds_;
  std::mt19937 rng_;
  std::vector<uint32_t> triangles_;
};

}  // namespace sombra::test
