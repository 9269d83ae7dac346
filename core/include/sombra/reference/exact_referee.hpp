#pragma once
// The exact referee (docs/EXACTNESS.md, "The definition"): for each pixel of a view, the shadow
// bit that the definition states about exact real numbers, decided by filtered exact predicates
// (no tolerance anywhere), and whether comparisons count the pixel. Every precise method is judged
// by it, and a method hands it the pixels whose float decision it doubts (the renderer re-decides
// them here).
//
// A pixel's sample is the exact point where its ray, from camera.position along the float
// direction PinholeRays::direction(i + 0.5f, j + 0.5f) (as rounded on the CPU), meets the plane of
// the triangle the method's G-buffer has at the pixel. It is shadowed iff some other triangle with
// non-collinear corners crosses the open segment from it to the light (the open ray towards it
// for w = 0) transversally: sample and light strictly on opposite sides of that triangle's plane,
// the crossing in the closed triangle. Compared iff the camera and the light lie strictly on the
// same side of the sample's plane. A sample whose ray meets its triangle's plane in no single
// point (a degenerate triangle, a ray parallel to the plane) is lit and not compared, as is the
// background. The answer depends only on these float inputs: translating scene, camera and light
// by a vector that keeps every coordinate exact changes no bit.
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "sombra/scene/scene.hpp"

namespace sombra {

// The sample where the ray through image point (x, y) of a view (in pixels from the top-left
// corner: pixel (i, j)'s centre is (i + 0.5, j + 0.5)) meets the plane of `triangle`.
struct ImagePoint {
  float x = 0.0f;
  float y = 0.0f;
  uint32_t triangle = 0;
};

struct RefereeMasks {
  std::vector<uint8_t> mask;      // 1 lit, 0 shadow
  std::vector<uint8_t> compared;  // 1 where comparisons count the pixel, 0 elsewhere
};

// Throws std::invalid_argument naming the problem unless `light` is one the referee answers for:
// every component finite and none subnormal (a subnormal is what a decimal below float's normal
// range, such as 1e-45, parses to), w >= 0, and not the zero direction.
void checkRefereeLight(const glm::vec4& light);

class ExactReferee {
 public:
  // Copies the scene's positions and triangles (the scene may be destroyed afterwards); the
  // structure that finds the triangles a segment may cross is built on first use. Throws
  // std::invalid_argument for a position that is not finite or a triangle index out of range.
  explicit ExactReferee(const Scene& scene);
  ~ExactReferee();
  ExactReferee(const ExactReferee&) = delete;
  ExactReferee& operator=(const ExactReferee&) = delete;

  uint32_t triangleCount() const;

  // Every pixel of the width x height view from `camera` (PinholeRays), `triangles` the triangle
  // ID the method's G-buffer has at each pixel, row-major (GBuffer::kNoHit: background). Throws
  // std::invalid_argument for a light checkRefereeLight() refuses, a camera whose position or ray
  // directions are not finite, a size that does not match `triangles`, or a triangle ID that is
  // neither kNoHit nor a triangle of the scene.
  RefereeMasks decideImage(const Camera& camera, uint32_t width, uint32_t height, const glm::vec4& light,
                           const std::vector<uint32_t>& triangles) const;
  // The same for the pixels `pixels` (indices into that image) only: entry i of each mask is
  // pixels[i]'s. Also throws for a pixel index outside the image.
  RefereeMasks decidePixels(const Camera& camera, uint32_t width, uint32_t height, const glm::vec4& light,
                            const std::vector<uint32_t>& triangles, const std::vector<uint32_t>& pixels) const;
  // The mask bits of samples at arbitrary image points of the view (finite coordinates).
  std::vector<uint8_t> decidePoints(const Camera& camera, uint32_t width, uint32_t height, const glm::vec4& light,
                                    const std::vector<ImagePoint>& points) const;
  // Whether the sample at `point` lies in its own closed triangle, in front of the camera (false
  // where it is not defined).
  bool onOwnTriangle(const Camera& camera, uint32_t width, uint32_t height, const ImagePoint& point) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sombra
