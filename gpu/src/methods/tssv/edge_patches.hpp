#pragma once
// Edge patches of the tessellation method: the edge instances, with an instance of more opposite
// vertices than one patch can cast split into several patches (Ch. 6.3: the tessellation factor
// 2|m| - 1 of Alg. 7 is limited, so is |m| <= opposite count).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "sombra/topology/adjacency.hpp"

namespace sombra::gpu {

// The opposite count one patch may have under the device's maxTessellationGenerationLevel
// (>= 1): the largest n with 2n - 1 <= level.
uint32_t maxPatchOpposites(uint32_t maxTessellationLevel);

// (A, B, first opposite, opposite count) per patch: every instance of `adjacency` in order, cut
// into consecutive runs of at most `maxOpposites` (>= 1) opposite vertices. The multiplicities of
// an instance's patches sum to the instance's.
std::vector<glm::uvec4> edgePatches(const EdgeAdjacency& adjacency, uint32_t maxOpposites);

}  // namespace sombra::gpu
