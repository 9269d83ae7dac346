#pragma once
// Alg. 5 lines 6-9, shared by the Naive and Robust3 kernels: the oriented light plane through an
// edge V1 V2 and a homogeneous light, and the side of an opposite vertex against it.
#include <glm/glm.hpp>

#include "sombra/topology/adjacency.hpp"

namespace sombra::kernels {

inline glm::vec4 lightPlane(const glm::vec3& v1, const glm::vec3& v2, const glm::vec4& light) {
  const glm::vec3 v = glm::vec3(light) - v1 * light.w;
  // A zero cross product normalizes to NaN, whose side is 0 below: the vertex counts as on the plane.
  const glm::vec3 n = glm::normalize(glm::cross(v1 - v2, v));
  return glm::vec4(n, -glm::dot(n, v1));
}

// +1 above, -1 below, 0 on the plane; for V1 < V2 this is the multiplicity of V1->V2 from that
// vertex, i.e. the facing of the triangle V1 V2 OV.
inline int sideOfLightPlane(const glm::vec4& plane, const glm::vec3& opposite) {
  return facing(plane, glm::vec4(opposite, 1.0f));
}

}  // namespace sombra::kernels
