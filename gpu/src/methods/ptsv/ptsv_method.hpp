#pragma once
// Method ptsv: per-triangle shadow volumes against a hierarchy of view samples (Sintorn, Olsson,
// Assarsson 2011; Ch. 3.2.2 and 8.2.1), in compute shaders, exact (ptsv_common.glslh).
#include <memory>

#include "shadow_method.hpp"
#include "sombra/gpu/methods.hpp"

namespace sombra::gpu {

// Per frame: the view-sample hierarchy with options.ptsvBranching children per cell (stage
// "hierarchy", once for all lights); per light the triangles' shadow frusta, classified against
// the root ("frusta"), a breadth-first traversal, one queue of (triangle, cell) pairs per level,
// an invocation per pair, so that a large triangle's work spreads over the whole device
// ("traversal"), and the mask from the marked cells and samples ("resolve"). Throws
// InputError("--ptsv-branching", ...) for a branching factor other than 8, 16, 32 or 64.
std::unique_ptr<ShadowMethod> createPtsvMethod(const MethodSetup& setup);

// The bytes createPtsvMethod() allocates for a scene and view of `size` (any branching factor).
uint64_t ptsvMemoryEstimate(const WorkloadSize& size);

}  // namespace sombra::gpu
