#pragma once
// A method's shadow mask against the exact reference traced from the method's own G-buffer: the
// check every precise method must pass (issue 3, Sec. 3), shared by the tests and `sombra compare`.
#include <cstdint>
#include <vector>

#include "sombra/image/gbuffer.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra {

struct ReferenceComparison {
  std::vector<uint8_t> reference;  // the exact mask of the G-buffer's samples
  uint64_t surfacePixels = 0;
  uint64_t comparedPixels = 0;  // surface samples whose visible side faces the light
  // Over the compared pixels (the others take the reference's value): differing ones, and among
  // them those next to a reference shadow boundary in the image (8-neighbourhood).
  MaskComparison mask;
  // Differing pixels not next to a boundary in the image but at one inside their own footprint:
  // the reference differs at a corner of the pixel (the point where the ray through the corner
  // meets the plane of the pixel's triangle) from its value at the centre, or the sample lies
  // outside its own triangle (the rasterizer's sub-pixel snapping covered a pixel centre that
  // the exact edge leaves out, so the sample is not on the surface).
  uint64_t differingBoundaryInPixel = 0;
  // Differing pixels at no boundary at all: errors of the method. Their indices, ascending.
  std::vector<uint32_t> elsewhere;
};

// `gbuffer` must come from `scene` seen from `camera` (PinholeRays convention), `mask` from the
// method on it for `light` (width * height values 0 or 1), `embree` from `scene`. Throws
// std::invalid_argument when sizes or triangle indices do not match.
ReferenceComparison compareWithReference(const EmbreeScene& embree, const Scene& scene, const Camera& camera,
                                         const glm::vec4& light, const GBuffer& gbuffer,
                                         const std::vector<uint8_t>& mask);
// The same for scene.light.
inline ReferenceComparison compareWithReference(const EmbreeScene& embree, const Scene& scene, const Camera& camera,
                                                const GBuffer& gbuffer, const std::vector<uint8_t>& mask) {
  return compareWithReference(embree, scene, camera, scene.light, gbuffer, mask);
}

}  // namespace sombra
