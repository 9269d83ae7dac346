#version 460
#extension GL_GOOGLE_include_directive : require
// After the clusters are counted: the sizes of the levels, the clusters at level 1 and above them
// one node per `branching` consecutive nodes of the level below, at least one, so that the root
// always gets its boxes; and the place pass's indirect dispatch, one invocation per cluster in
// rows of at most 65,535 groups (linear_invocation.glslh).
layout(local_size_x = 1) in;

#include "view_sample_key_build.glslh"

void main() {
  uint n = min(clusterCount, pc.capacity);
  uint groups = (n + 63u) / 64u;
  uint x = min(groups, 65535u);
  placeArgs[0] = x;
  placeArgs[1] = x == 0u ? 0u : (groups + x - 1u) / x;
  placeArgs[2] = 1u;
  levels[1].size = uvec2(n, 1u);
  for (uint level = 2u; level <= pc.topLevel; ++level) {
    n = max((n + pc.branching - 1u) / pc.branching, 1u);
    levels[level].size = uvec2(n, 1u);
  }
}
