#pragma once
// The float inputs of a predicate as the numbers of one filter stage, points taken into a frame at
// `origin` (the predicates are translation-invariant): for BoundedDouble the rounded difference,
// whose magnitude is that of the offset, so the filter is as strong far from the world's origin as
// near it; for intervals and exact numbers the difference in their own arithmetic (an interval of
// one rounding, or exact). Directions and w are not moved.
#include <type_traits>

#include <glm/glm.hpp>

#include "bounded_double.hpp"
#include "sample_predicates.hpp"

namespace sombra {

template <class NT>
struct StageInputs {
  glm::vec3 origin{0.0f};

  static NT difference(float a, float b) {
    if constexpr (std::is_same_v<NT, BoundedDouble>)
      return BoundedDouble::difference(double(a), double(b));
    else
      return NT(double(a)) - NT(double(b));
  }
  NumberVector<NT> point(const glm::vec3& p) const {
    return {difference(p.x, origin.x), difference(p.y, origin.y), difference(p.z, origin.z)};
  }
  NumberVector<NT> vector(const glm::vec3& v) const { return {NT(double(v.x)), NT(double(v.y)), NT(double(v.z))}; }
  Corners<NT> corners(const TriangleCorners& t) const { return {{point(t[0]), point(t[1]), point(t[2])}}; }
  // (l - w origin, w): the same light in the frame.
  HomogeneousLight<NT> light(const glm::vec4& l) const {
    const NT w(double(l.w));
    return {vector(glm::vec3(l)) - vector(origin) * w, w};
  }
};

}  // namespace sombra
