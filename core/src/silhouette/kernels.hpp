#pragma once
// The multiplicity kernels behind SilhouetteExtractor (one algorithm or code path per file).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "sombra/silhouette/edge_planes.hpp"
#include "sombra/topology/adjacency.hpp"

namespace sombra::kernels {

// Kim (Alg. 4) and Alg. 5 from welded positions: append the encoded non-zero instances to `out`
// in ascending instance order.
void naiveMultiplicities(const EdgeAdjacency& adjacency, const glm::vec4& light, uint32_t bpm,
                         std::vector<uint32_t>& out);
void robust3Multiplicities(const EdgeAdjacency& adjacency, const glm::vec4& light, uint32_t bpm,
                           std::vector<uint32_t>& out);

// ReferenceEdge over blocks [firstBlock, lastBlock) of the plane data: write the encoded non-zero
// instances in ascending order to `out`, which must hold (lastBlock - firstBlock) * kLanes values
// (the SIMD kernel may write unspecified values past the returned count, within that space).
// Returns how many were written.
size_t referenceEdgeScalar(const EdgePlanes& planes, size_t firstBlock, size_t lastBlock,
                           const glm::vec4& light, uint32_t* out);
size_t referenceEdgeSimd(const EdgePlanes& planes, size_t firstBlock, size_t lastBlock,
                         const glm::vec4& light, uint32_t* out);

}  // namespace sombra::kernels
