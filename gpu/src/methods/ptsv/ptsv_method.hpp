#pragma once
// Methods ptsv and cptsv: per-triangle shadow volumes against a hierarchy of view samples
// (Sintorn, Olsson, Assarsson 2011; Ch. 3.2.2 and 8.2.1), and its clustered form, with the samples
// of each level-1 cell grouped into depth clusters (Sintorn, Kämpe, Olsson, Assarsson 2014), in
// compute shaders, exact (ptsv_common.glslh).
#include <memory>

#include "shadow_method.hpp"
#include "sombra/gpu/methods.hpp"

namespace sombra::gpu {

// Per frame: the view-sample hierarchy with options.viewSamples.branching children per cell (stage
// "hierarchy", once for all lights); per light the triangles' shadow frusta, classified against
// the root ("frusta"; none for the triangles the light's closed parts drop, ClosedPartRules, with
// options.viewSamples.closedParts), a breadth-first traversal, one queue of (triangle, cell) pairs per level,
// an invocation per pair, so that a large triangle's work spreads over the whole device
// ("traversal"), and the mask from the marked cells and samples ("resolve"). Throws
// OptionError(MemoryBudget, ...), naming the bytes it would need and what for, before allocating
// anything, where that is over options.memoryBudgetMiB or the device's limits. With
// options.workCounters it counts, summed over the frame's lights, "ptsv_cell_tests_level<L>"
// ((triangle, cell) classifications of the cells of level L >= 1, level 1 the cells of samples;
// the root's in the frusta stage), "ptsv_cells_settled_level<L>" (those that found the cell
// inside or outside the frustum, which ends the cell's subtree for the triangle),
// "ptsv_sample_tests" ((triangle, sample) decisions asked, a level-1 cell's pixels without a
// sample included) and "ptsv_cluster_tests", "ptsv_clusters_settled" (cptsv's depth clusters; 0 for
// ptsv); cptsv's keys start "cptsv_", and it counts "cptsv_wedge_culls" too (boxes, of cells or
// clusters, that straddled the frustum's planes and that its wedge test culled).
std::unique_ptr<ShadowMethod> createPtsvMethod(const MethodSetup& setup);

// ptsv with the depth clusters of view_samples/view_sample_clusters.hpp, built in the "hierarchy"
// stage, and the wedge test (wedgeCulls(), shadow_frustum.glslh: a box beyond an edge of the
// frustum culled by the sum of the two planes that meet there); options.viewSamples.memoryReduction
// picks the clusters' layout (auto: pooled where the dense slots would take more than 256 MiB or
// would not fit). options.viewSamples.hierarchy Morton builds the thesis' hierarchy instead
// (view_samples/view_sample_key_hierarchy.hpp: the clusters sorted by Morton key, B consecutive a
// node), the traversal the same but at level 1, where a straddling cluster's samples are decided.
// The same mask as ptsv, bit for bit.
std::unique_ptr<ShadowMethod> createCptsvMethod(const MethodSetup& setup);

// The bytes createPtsvMethod() allocates for a scene and view of `size` (any branching factor).
uint64_t ptsvMemoryEstimate(const WorkloadSize& size);
// The bytes createCptsvMethod() allocates at B = 32 with the memory reduction on auto.
uint64_t cptsvMemoryEstimate(const WorkloadSize& size);

}  // namespace sombra::gpu
