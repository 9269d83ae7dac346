#pragma once
// The mask of the rt-cpu method: Embree's shadow rays (shadow_tracer.hpp), fast, and the exact
// referee (exact_referee.hpp) for the pixels whose bit the tracer's tolerances decided, so that the
// mask is the referee's wherever it is judged.
#include <cstdint>
#include <vector>

#include "sombra/image/gbuffer.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/shadow_tracer.hpp"

namespace sombra {

struct ExactShadowMask {
  std::vector<uint8_t> mask;  // 1 lit, 0 shadow
  uint64_t redecided = 0;     // pixels the referee decided (ShadowTraceStats::doubtful)
  ShadowTraceStats trace;     // the shadow rays'
  double seconds = 0.0;       // rays and re-decision
};

// `gbuffer` is the G-buffer of `camera`'s pixel rays (traceGBuffer(), the referee's samples);
// `embree` and `referee` are made from one scene. Throws as traceShadowMask() and
// ExactReferee::decidePixels().
ExactShadowMask exactShadowMask(const EmbreeScene& embree, const ExactReferee& referee, const Camera& camera,
                                const GBuffer& gbuffer, const glm::vec4& light);

}  // namespace sombra
