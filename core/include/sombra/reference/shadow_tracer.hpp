#pragma once
// Exact shadow masks: one occlusion ray per surface sample towards the light, without any bias.
// A ray starts on its own triangle; instead of offsetting it, a filter rejects the hits on that
// triangle and the contact hits that only the rounding of the start point produces.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "sombra/image/gbuffer.hpp"
#include "sombra/reference/embree_scene.hpp"

namespace sombra {

struct ShadowTraceStats {
  uint64_t rays = 0;  // rays traced (background samples trace none)
  double seconds = 0.0;
  double raysPerSecond = 0.0;
};

// Returns one value per point: 1 lit, 0 shadow. Point i is shadowed when the segment from
// points[i] to the light (point light: w != 0 at light.xyz / w; directional: w = 0 towards
// light.xyz, unbounded) hits a triangle other than ignoreTriangle[i] (points[i]'s own triangle,
// < embree.triangleCount()). No ray is offset; hits that only come from the rounding of points[i]
// are not counted (see shadow_tracer.cpp): hits within 4 ulps of the scene scale
// (EmbreeScene::coordinateScale()) of the own triangle's plane and within 4000 such ulps of
// points[i], and hits on triangles coplanar with the own one (within 1e-3 rad) whose plane
// passes within 64 such ulps of points[i].
// ignoreTriangle[i] == GBuffer::kNoHit marks a background sample: 1, not traced.
// Packets hold 16 consecutive points; if imageWidth > 0 the points are instead a row-major image
// that wide (points.size() a multiple of it) and packets are its 4x4 tiles, whose rays are more
// coherent. Throws std::invalid_argument when the vectors differ in size, the width does not
// divide them or a triangle index is out of range; std::runtime_error on an Embree error.
std::vector<uint8_t> traceShadowMask(const EmbreeScene& embree, const std::vector<glm::vec3>& points,
                                     const std::vector<uint32_t>& ignoreTriangle, const glm::vec4& light,
                                     ShadowTraceStats* stats = nullptr, uint32_t imageWidth = 0);

// The mask of a G-buffer: its positions, each ignoring its own triangle, traced in 4x4 tiles.
std::vector<uint8_t> traceShadowMask(const EmbreeScene& embree, const GBuffer& gbuffer, const glm::vec4& light,
                                     ShadowTraceStats* stats = nullptr);

}  // namespace sombra
