#pragma once
// Method rt: ray-query shadows from the G-buffer over a BLAS of the whole soup in a one-instance TLAS.
#include <memory>

#include "shadow_method.hpp"

namespace sombra::gpu {

// The pass must outlive the method; `scene` is the one the pass was made from. Candidate hits are
// filtered as the CPU reference filters them (own triangle, rounding contacts, the light-plane
// rules of reference/shadow_tracer.hpp on a per-triangle plane buffer made once). Builds the acceleration structures once (and, with
// `rebuildEveryFrame`, again at the start of every frame, timed as stage "as_build"). Throws
// "method rt needs ..." when the device lacks ray query, acceleration structures or buffer
// device addresses.
std::unique_ptr<ShadowMethod> createRtMethod(const Context& context, const Scene& scene, const GBufferPass& gbuffer,
                                             bool rebuildEveryFrame);

}  // namespace sombra::gpu
