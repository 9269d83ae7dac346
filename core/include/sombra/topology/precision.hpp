#pragma once
// How much of float's precision a scene's coordinates leave for its shapes: CAD models placed far
// from the origin keep few bits across their smallest features.
#include <cstdint>

#include "sombra/scene/scene.hpp"

namespace sombra {

struct CoordinatePrecision {
  float largestCoordinate = 0.0f;  // largest |x|, |y| or |z| of any position
  float spacing = 0.0f;            // float's spacing (ulp) at largestCoordinate
  float shortestEdge = 0.0f;       // shortest non-zero triangle edge; 0 when there is none
  // shortestEdge / spacing: how many representable steps the smallest feature spans at worst
  // (infinite when spacing is 0, i.e. every coordinate is 0).
  double stepsAcrossShortestEdge = 0.0;
  // Fewer than kPreciseSteps steps: shapes, planes and facings are rounded visibly.
  bool losesPrecision = false;
};

// Below 2^10 steps across the shortest edge, plane and orientation tests of that edge's
// triangles see rounding of more than a thousandth of its length.
inline constexpr double kPreciseSteps = 1024.0;

// Every triangle's three edges (as stored, not welded). O(triangles).
CoordinatePrecision analyzePrecision(const Scene& scene);

}  // namespace sombra
