#pragma once
// A method's shadow mask against the exact referee on the method's own G-buffer: the check every
// precise method must pass (issue 3, Sec. 3; docs/EXACTNESS.md), shared by the tests,
// `sombra compare`, `quality` and the bench's exactness count.
#include <cstdint>
#include <vector>

#include "sombra/image/gbuffer.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra {

struct ReferenceComparison {
  std::vector<uint8_t> reference;  // the referee's mask of the G-buffer's pixels
  std::vector<uint8_t> compared;   // the referee's compared pixels (1)
  uint64_t surfacePixels = 0;
  uint64_t comparedPixels = 0;  // the camera and the light strictly on the same side of the sample's plane
  // Over the compared pixels (the others take the reference's value): differing ones, and among
  // them those next to a reference shadow boundary in the image (8-neighbourhood).
  MaskComparison mask;
  // Differing pixels not next to a boundary in the image but at one inside their own footprint:
  // the referee's bit at a corner of the pixel (the sample where the ray through the corner meets
  // the plane of the pixel's triangle) differs from its bit at the centre, or the centre's sample
  // lies outside its own closed triangle or behind the camera (the rasterizer's sub-pixel snapping
  // covered a pixel centre that the exact edge leaves out, so the sample is not on the surface).
  uint64_t differingBoundaryInPixel = 0;
  // Differing pixels of either boundary class whose sample lies outside its own closed triangle or
  // behind the camera: the G-buffer's triangle does not hold the pixel's ray (sub-pixel snapping at
  // its edge), so the sample is a point of its plane beyond the edge, which may lie under a
  // neighbour's surface. The G-buffer's doing, not the method's: budgets for boundary pixels leave
  // them out.
  uint64_t differingOffOwnTriangle = 0;
  // Differing pixels at no boundary at all: errors of the method. Their indices, ascending.
  std::vector<uint32_t> elsewhere;
};

// `gbuffer` must come from the referee's scene seen from `camera` (PinholeRays convention) and
// `mask` from the method on it for `light` (width * height values 0 or 1); only the G-buffer's
// triangle IDs are used. Throws std::invalid_argument when sizes or triangle IDs do not match, or
// for what ExactReferee refuses (a light checkRefereeLight() refuses, a camera without finite rays).
ReferenceComparison compareWithReference(const ExactReferee& referee, const Camera& camera, const glm::vec4& light,
                                         const GBuffer& gbuffer, const std::vector<uint8_t>& mask);

}  // namespace sombra
