#pragma once
// Method rt: ray-query shadows from the G-buffer over a BLAS of the whole soup in a one-instance TLAS.
#include <memory>

#include "shadow_method.hpp"

namespace sombra::gpu {

// Candidate hits are filtered as the CPU reference filters them (own triangle, rounding contacts,
// the light-plane rules of reference/shadow_tracer.hpp on a per-triangle plane buffer made once).
// Builds the acceleration structures once (and, with options.rt.rebuild EveryFrame, again at the start
// of every frame, timed as stage "as_build"). The light comes per frame.
std::unique_ptr<ShadowMethod> createRtMethod(const MethodSetup& setup);

}  // namespace sombra::gpu
