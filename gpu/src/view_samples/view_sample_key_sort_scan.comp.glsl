#version 460
#extension GL_GOOGLE_include_directive : require
// One pass of the clusters' radix sort, second step, in one work group of one invocation per
// digit: the counts, digit-major, replaced by their exclusive prefix sums, so that each block's
// keys of each digit go after those of the lower digits and of the earlier blocks.
layout(local_size_x = 256) in;

#include "view_sample_key_build.glslh"

shared uint firsts[kKeyDigits];

void main() {
  uint blocks = sortBlocks();
  uint d = gl_LocalInvocationID.x;
  uint total = 0u;
  for (uint b = 0u; b < blocks; ++b) total += counts[d * blocks + b];
  firsts[d] = total;
  memoryBarrierShared();
  barrier();
  if (d == 0u) {
    uint sum = 0u;
    for (uint i = 0u; i < kKeyDigits; ++i) {
      uint t = firsts[i];
      firsts[i] = sum;
      sum += t;
    }
  }
  memoryBarrierShared();
  barrier();
  uint next = firsts[d];
  for (uint b = 0u; b < blocks; ++b) {
    uint c = counts[d * blocks + b];
    counts[d * blocks + b] = next;
    next += c;
  }
}
