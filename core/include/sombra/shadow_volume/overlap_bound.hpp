#pragma once
// How deep shadow volumes can overlap: the counter width a stencil method needs.
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

namespace sombra {

// An upper bound on the shadow-volume count of every point of space from `light` (homogeneous,
// w > 0 point, w = 0 direction towards the light): the number of triangles whose shadow frustum
// (the region the triangle hides from the light) may hold one point. buildShadowVolume orients
// every triangle's frustum outwards, so a sample's stencil count (Alg. 1, 3) is the number of
// frusta holding it, never more than this bound; a b-bit counter reads it exactly when the bound
// is below 2^b.
//
// Directions from the light are binned: `cells` x `cells` cells on each face of a cube around a
// point light, or over the scene's extent across a directional light. Each triangle adds one to
// every cell its projection's bounding box meets, widened by a margin that covers rounding, and a
// triangle reaching the light adds one to every cell; the bound is the fullest cell. Every index
// must be < positions.size() and `cells` > 0. Time O(triangles + cells^2).
uint32_t volumeOverlapBound(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                            const glm::vec4& light, uint32_t cells = 256);

}  // namespace sombra
