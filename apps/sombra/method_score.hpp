#pragma once
// A method's mask against the exact referee on its own G-buffer, as compare and quality report
// it: the pixel counts of compareWithReference() and the Eq. 4.5 coverage scores.
#include <cstdint>
#include <vector>

#include "method_runner.hpp"
#include "sombra/image/coverage_score.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::cli {

struct MethodScore {
  ReferenceComparison comparison;
  // The method's mask where the referee compares it, the referee's elsewhere (samples facing away
  // from the light, or edge-on to it, are in shadow for every method by their shading): what the
  // difference image and the scores compare.
  std::vector<uint8_t> compared;
  CoverageScores coverage;  // over the surface pixels
};

// `r` rendered `scene` (its camera) with `lights` at width x height; the score of mask `light`.
// `referee` is made from `scene`.
MethodScore scoreMethod(const ExactReferee& referee, const Scene& scene, const std::vector<glm::vec4>& lights,
                        const MethodRendering& r, uint32_t light, uint32_t width, uint32_t height);

}  // namespace sombra::cli
