#pragma once
// The referee's candidate search: every triangle that the open segment from a sample to the light
// may cross, found by tracing a float ray through Embree 3 user geometry whose boxes are the
// triangles' corner boxes grown by a margin that covers every rounding between the exact segment
// and the ray Embree traverses. Candidates get the exact test (FilteredSample::occludedBy); a
// triangle that is not a candidate cannot cross the segment.
//
// The argument, in the candidate frame q = (x - o) s (o the centre of the scene's box, s a power of
// two that puts the box inside [-1, 1]^3; a similarity, so the frame changes no incidence):
// - A box is the triangle's corner box, computed in double and rounded outwards to float, then
//   grown by kBoxMargin = 2^-13 (in float: by at least 0.99 kBoxMargin).
// - The ray starts at q~, the float nearest to the centre of the sample's enclosure
//   (FilteredSample::enclosure()), admitted only when q~ is within kSampleError = 2^-18 of every
//   point of that enclosure (so of the exact sample q) and |q~| <= kReach = 16 in every coordinate.
// - Its direction is the double offset from q~ to the light (the light itself for w = 0) scaled by
//   a power of two to a largest component in [0.5, 1), rounded to float: each component off by at
//   most 2^-25, and the double offsets off by a relative 2^-52. For a point light the ray ends past
//   the light (tfar rounded up, inf beyond float range); a directional one's never ends.
// - A point x of the exact segment inside the scene's box is reached at a ray parameter
//   t <= 2 |x - q~| < 64 (|dir| >= 0.5), where the ray passes within
//   2^-18 + 64 sqrt(3) 2^-25 (+ the negligible double offsets) < 2^-17 of x.
// - So where the segment crosses triangle T at x (x in T's corner box), the ray runs through the
//   ball of radius 0.99 kBoxMargin around x, inside T's grown box, along a chord longer than
//   2^-12.1: an interval of t longer than 2^-12.9. Embree's robust traversal
//   (RTC_SCENE_FLAG_ROBUST: slab tests whose near and far t are rounded outwards, Ize 2013) errs
//   by a few ulps of t < 64, below 2^-16, far less than that interval: it reaches T.
// A sample that is not admitted (an enclosure too wide, a sample far outside the scene) is
// answered Unbounded, and its caller tests every triangle.
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "filtered_sample.hpp"

namespace sombra {

// Decides the exact crossing of one candidate triangle; called from Embree's traversal, so it must
// not throw.
class CandidateTest {
 public:
  virtual ~CandidateTest() = default;
  virtual bool occludes(uint32_t triangle) const = 0;
};

class CrossingCandidates {
 public:
  static constexpr double kBoxMargin = 0x1p-13;
  static constexpr double kSampleError = 0x1p-18;
  static constexpr double kReach = 16.0;

  // Builds the boxes and Embree's BVH over them. Throws std::runtime_error on an Embree error.
  CrossingCandidates(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles);
  ~CrossingCandidates();
  CrossingCandidates(const CrossingCandidates&) = delete;
  CrossingCandidates& operator=(const CrossingCandidates&) = delete;

  enum class Result { Occluded, Clear, Unbounded };

  // What search() needs of one light (checkRefereeLight() accepts it), made once per light: a
  // point light's position in the candidate frame, (l / w - o) s in double, or a directional
  // light's (x, y, z).
  struct Target {
    bool pointLight = false;
    glm::dvec3 light{0.0};
  };
  Target target(const glm::vec4& light) const;

  // Traces the sample enclosed by `point` (world coordinates) towards the light of `target` and
  // asks `test` about each candidate until one occludes: Occluded if one did, Clear if none,
  // Unbounded (nothing asked) where the sample is not admitted. Runs in ScopedNearestRounding
  // (rounding_modes.hpp), as Embree's traversal then does.
  Result search(const PointEnclosure& point, const Target& target, const CandidateTest& test) const;

 private:
  struct Embree;
  std::unique_ptr<Embree> embree_;
  glm::dvec3 origin_{0.0};
  double scale_ = 1.0;
};

}  // namespace sombra
