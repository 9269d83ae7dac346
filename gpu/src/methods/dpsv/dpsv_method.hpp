#pragma once
// Method dpsv: Deep Partitioned Shadow Volumes (Gerhards, Mora, Aveneau, Ghazanfarpour 2015;
// Mora et al., EGSR 2016; Ch. 3.2.1 and 8.2.2): a TOP tree of the triangles' shadow planes, built
// in compute shaders every frame and light, traversed per view sample; exact (dpsv_common.glslh).
#include <memory>

#include "shadow_method.hpp"
#include "sombra/gpu/methods.hpp"

namespace sombra::gpu {

// Per light: the triangles' shadow frusta ("frusta"), the tree, inserted in a fixed pseudo-random
// order of the triangles (a permutation of their indices), so that the same scene and light give
// the same tree bit for bit, every node's least depth from the light and the traversal's copy of the
// nodes, an image (dpsv_nodes.glslh) ("tree_build"), the traversal with options.dpsv ("traversal"; the
// stack traversal's float filter there, then the careful traversal of the samples it leaves,
// "careful_traversal"). With options.workCounters it counts, summed over the frame's lights:
// "dpsv_samples" (view samples traversed), "dpsv_nodes" (nodes their traversals enter, a node
// skipped by its depth included), "dpsv_nodes_per_sample" (their quotient) and "dpsv_nodes_p99"
// (the 99th percentile of one sample's nodes). Needs subgroupBallot. Throws OptionError(MemoryBudget, ...), naming
// the bytes of the tree, before allocating anything, where it is over options.memoryBudgetMiB or
// the device's limits.
std::unique_ptr<ShadowMethod> createDpsvMethod(const MethodSetup& setup);

// The bytes createDpsvMethod() allocates for a scene of `size.triangles` and a G-buffer of
// `size.width` x `size.height`.
uint64_t dpsvMemoryEstimate(const WorkloadSize& size);

}  // namespace sombra::gpu
