#pragma once
// HSSV octree construction, improved build of Sec. 7.7.1, parallel with oneTBB.
//
// First pass, top-down: the root is classified for every edge instance; a PE instance of node V is
// classified for the 8 children of V, the children with equal results form groups (a mask each).
// A group shared by enough children (>= 2 for Bitmask8, all 8 for AllSiblings) is stored in V under
// its mask, otherwise in each child under 0xFF. PE children go on down, except at the lowest level,
// where they are stored like SE. Second pass, bottom-up (after a node's subtree is done): IDs that
// enough children hold under 0xFF (PE or SE with one multiplicity) move up to the node under the
// mask of those children. Optional third pass: a partial-mask group smaller than
// smallGroupThreshold moves down into its children.
#include <cstdint>

#include "sombra/octree/octree.hpp"
#include "sombra/topology/adjacency.hpp"

namespace sombra {

// Eq. 7.4, S = e * 8^d * V_d * c MB with e the edge count in millions, V_3..5 = 0.93, 0.53, 0.30 as
// measured in the thesis (V_1, V_2, V_6 extrapolated with their ratio), c = 1 for AllSiblings and
// 0.32 * (1 - 0.2114) for Bitmask8 (Table 7.5's "New"). Returned in bytes; it bounds the 32-bit
// intermediate sets of the build, the compact result is several times smaller.
uint64_t estimateOctreeBytes(uint32_t edgeCount, const OctreeParameters& parameters);

// Half of the machine's physical memory.
uint64_t defaultOctreeBudget();

struct OctreeBuildOptions {
  uint64_t budgetBytes = 0;  // 0: defaultOctreeBudget()
  bool quiet = false;        // no estimate in the log and no progress bar (a renderer building its own)
};

// Logs the estimate (spdlog info), then builds with a progress bar (util/progress.hpp), both unless
// options.quiet, the outside hierarchy too when parameters.outsideDepth > 0. Throws std::invalid_argument for bad parameters
// and std::runtime_error, saying what to lower, when the estimate exceeds the budget.
Octree buildOctree(const EdgeAdjacency& adjacency, const Bounds& sceneBounds, const OctreeParameters& parameters,
                   const OctreeBuildOptions& options = {});

// The outside hierarchy around the root box `root` (outside_geometry.hpp) with the same build
// passes and compression as the octree: six face trees of depth parameters.outsideDepth (> 0).
OutsideHierarchy buildOutsideHierarchy(const EdgeAdjacency& adjacency, const OctreeGeometry& root,
                                       const OctreeParameters& parameters);

}  // namespace sombra
