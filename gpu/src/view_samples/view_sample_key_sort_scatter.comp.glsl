#version 460
#extension GL_GOOGLE_include_directive : require
// One pass of the clusters' radix sort, last step: per block (one invocation each), its keys with
// their slots moved in order to where the scan put their digit, into the other half; keys of one digit
// keep their order, so that the passes, lowest digit first, sort by the whole key.
layout(local_size_x = 64) in;

#include "view_sample_key_build.glslh"
#include "linear_invocation.glslh"

void main() {
  uint blocks = sortBlocks();
  uint block = linearInvocation();
  if (block >= blocks) return;
  uint next[kKeyDigits];
  for (uint d = 0u; d < kKeyDigits; ++d) next[d] = counts[d * blocks + block];
  uint from = pc.sortIn * pc.capacity, to = (1u - pc.sortIn) * pc.capacity;
  uint end = min(min(clusterCount, pc.capacity), (block + 1u) * kKeySortBlock);
  for (uint i = block * kKeySortBlock; i < end; ++i) {
    uvec4 entry = imageLoad(sortImage, sortTexel(from + i));
    imageStore(sortImage, sortTexel(to + next[digitOf(entry.xy)]++), entry);
  }
}
