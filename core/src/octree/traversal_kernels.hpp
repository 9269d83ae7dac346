#pragma once
// The Highway (SIMD, dynamic dispatch) parts of the octree traversal's Simd kernel.
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "ascending_edges.hpp"
#include "sombra/octree/instance_planes.hpp"

namespace sombra::octree_kernels {

// The most instances potentialMultiplicities() takes at once.
inline constexpr uint32_t kMaxPotentialBatch = 32;

// multiplicities[k] = planes.multiplicity(ids[k], light) for k < count (<= kMaxPotentialBatch),
// rounding exactly like it: planes gathered per lane, Mul and Add in facing()'s order. ids must
// hold a multiple of 16 entries covering count, every one a valid instance.
void potentialMultiplicities(const InstancePlanes& planes, const uint32_t* ids, uint32_t count,
                             const glm::vec4& light, int32_t* multiplicities);

// AscendingEdges::drain() with vectors: the same values, written to out, which must have room for
// every added edge plus 16 (the tail of the last vector store may land there).
size_t drainAscending(AscendingEdges& edges, uint32_t* out, uint32_t bpm);

}  // namespace sombra::octree_kernels
