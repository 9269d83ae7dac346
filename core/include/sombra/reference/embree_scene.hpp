#pragma once
// An Embree 3 device and BVH over one scene's triangles, as the exact reference traces them.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "sombra/scene/scene.hpp"
#include "sombra/topology/adjacency.hpp"

namespace sombra {

class EmbreeScene {
 public:
  // Copies the scene's triangles into one Embree triangle geometry (the scene may be destroyed
  // afterwards), makes the triangles' planes and builds a high-quality BVH with robust
  // (watertight) intersection and context filter functions enabled. Throws std::runtime_error carrying Embree's message on failure.
  explicit EmbreeScene(const Scene& scene);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Committed scene; rtcIntersect/rtcOccluded hits report the scene triangle index as primID.
  RTCScene handle() const { return scene_; }
  uint32_t triangleCount() const { return triangleCount_; }
  double buildSeconds() const { return buildSeconds_; }
  // Largest absolute vertex coordinate: the scale of rounding errors of points on the scene.
  float coordinateScale() const { return coordinateScale_; }

  // Unit normal of triangle t's plane (t < triangleCount()), or zero if it has no area.
  glm::vec3 unitNormal(uint32_t t) const {
    const uint32_t* v = indices_ + 3 * size_t(t);
    const glm::vec3 p0 = vertex(v[0]);
    const glm::vec3 n = glm::cross(vertex(v[1]) - p0, vertex(v[2]) - p0);
    const float length = glm::length(n);
    return length > 0.0f ? n / length : glm::vec3(0.0f);
  }

  // Corner k < 3 of triangle t as stored.
  glm::vec3 corner(uint32_t t, uint32_t k) const { return vertex(indices_[3 * size_t(t) + k]); }

  // Plane of triangle t as topology's trianglePlane() makes it, made once with the scene:
  // facing(plane(t), light) is the facing the shadow-volume methods give t.
  const glm::vec4& plane(uint32_t t) const { return planes_[t]; }

  // Throws std::runtime_error naming `operation` if Embree recorded an error since the last check.
  void throwIfError(const std::string& operation) const;

 private:
  glm::vec3 vertex(uint32_t i) const {
    const float* p = vertices_ + 3 * size_t(i);
    return {p[0], p[1], p[2]};
  }

  struct ErrorLog;
  std::unique_ptr<ErrorLog> errors_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  const float* vertices_ = nullptr;   // Embree's copies, owned by the scene's geometry
  const uint32_t* indices_ = nullptr;
  std::vector<glm::vec4> planes_;
  uint32_t triangleCount_ = 0;
  double buildSeconds_ = 0.0;
  float coordinateScale_ = 0.0f;
};

}  // namespace sombra
