#pragma once
// The referee's decisions for one sample, by filtered exact predicates: each sign is first taken
// from interval arithmetic (CGAL::Interval_nt<false>: every operation rounds its bounds outwards,
// so the interval holds the exact value of the polynomial; where it excludes 0 its sign is the
// exact sign) and only where the interval holds 0 is the polynomial evaluated exactly
// (CGAL::Mpzf: exact sums and products of doubles, no rounding at all). Inputs are floats, exact
// as doubles, so no rounding enters anywhere but in the filter's intervals.
//
// Every member function must run inside a ScopedUpwardRounding (upward_rounding.hpp).
#include <optional>

#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>
#include <glm/glm.hpp>

#include "sample_predicates.hpp"

namespace sombra {

using Interval = CGAL::Interval_nt<false>;

// The exact sign of lightSide(t, light).
int lightSideSign(const TriangleCorners& t, const glm::vec4& light);

class FilteredSample {
 public:
  // The sample of the ray camera + s direction on the plane of `own`, lit by `light`.
  FilteredSample(const glm::vec3& camera, const glm::vec3& direction, const TriangleCorners& own,
                 const glm::vec4& light);

  // The ray meets the plane of its triangle in one point: D != 0 (a degenerate triangle has n = 0).
  bool defined() const { return alongSign_ != 0; }
  // The camera and the light strictly on the same side of the sample's plane (defined() only).
  bool compared() const;
  // The sample lies in its own closed triangle, in front of the camera (defined() only).
  bool onOwnTriangle() const;
  // T crosses the open segment from the sample to the light transversally: the sample and the
  // light strictly on opposite sides of T's plane, the crossing in closed T. `lightSide` is
  // lightSideSign(t, light) (0: T never occludes). defined() only.
  bool occludedBy(const TriangleCorners& t, int lightSide) const;

  // Enclosures of the sample's coordinates (defined() only; unbounded where D's interval holds 0).
  const Interval* point() const { return point_; }

 private:
  // The sign of f's polynomial: from its interval value, else from its exact value.
  template <class F>
  int sign(const F& f) const;

  struct Exact {
    SampleTerms<CGAL::Mpzf> terms;
    HomogeneousLight<CGAL::Mpzf> light;
    Corners<CGAL::Mpzf> own;
  };
  const Exact& exact() const;

  glm::vec3 camera_, direction_;
  TriangleCorners own_;
  glm::vec4 light_;
  Corners<Interval> ownIntervals_;
  HomogeneousLight<Interval> lightIntervals_;
  SampleTerms<Interval> terms_;
  Interval point_[3];
  int alongSign_ = 0;  // sign(D)
  mutable std::optional<Exact> exact_;  // made on the first sign the intervals cannot tell
};

}  // namespace sombra
