#version 460
#extension GL_GOOGLE_include_directive : require
// One pass of the clusters' radix sort, first step: per block of kKeySortBlock keys (one
// invocation each), how many of its keys have each value of this pass's digit.
layout(local_size_x = 64) in;

#include "view_sample_key_build.glslh"
#include "linear_invocation.glslh"

void main() {
  uint blocks = sortBlocks();
  uint block = linearInvocation();
  if (block >= blocks) return;
  uint histogram[kKeyDigits];
  for (uint d = 0u; d < kKeyDigits; ++d) histogram[d] = 0u;
  uint end = min(min(clusterCount, pc.capacity), (block + 1u) * kKeySortBlock);
  for (uint i = block * kKeySortBlock; i < end; ++i) ++histogram[digitOf(imageLoad(sortImage, sortTexel(pc.sortIn * pc.capacity + i)).xy)];
  for (uint d = 0u; d < kKeyDigits; ++d) counts[d * blocks + block] = histogram[d];
}
