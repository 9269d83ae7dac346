#pragma once
// The Highway (SIMD, dynamic dispatch) kernels of ClusterExtractor (cluster_search.hpp).
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

namespace sombra::cluster_kernels {

// Writes to `list` (room for count + 16) the bounded clusters of [0, count) that their two boxes
// (ClusterExtractor's bounds, `stride` floats a row) do not skip for `light`, ascending, and
// returns how many: hssv_cluster_list.comp.glsl's test, the same operations in the same order.
uint32_t keptClusters(const float* bounds, size_t stride, uint32_t count, const glm::vec4& light, uint32_t* list);

// Tests the instances of clusters list[0 .. count) (of clusters 0 .. count where list is null),
// each four EdgePlanes blocks of `slotCount` slots from planes + cluster * its floats and its
// instances' IDs from ids + cluster * 64, with brute force's kernel, and stores the multiplicity
// of each silhouette instance at multiplicities[its ID]; a block whose two boxes (blockBounds +
// cluster * 64: ClusterExtractor's, where not null) skip it is not tested. Returns how many it
// stored.
uint32_t streamClusters(const float* planes, const uint32_t* ids, const float* blockBounds, uint32_t slotCount,
                        const uint32_t* list, uint32_t count, const glm::vec4& light, int8_t* multiplicities);

}  // namespace sombra::cluster_kernels
