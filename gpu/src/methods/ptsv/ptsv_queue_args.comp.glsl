#version 460
#extension GL_GOOGLE_include_directive : require
// Before a level's traversal: its indirect dispatch, one invocation per stored pair of the queue
// it reads, in rows of at most 65,535 groups (linear_invocation.glslh); and the other queue emptied
// for the pairs it appends.
layout(local_size_x = 1) in;

#include "ptsv_common.glslh"

void main() {
  uint count = min(queued[pc.inQueue], pc.capacity);
  uint groups = (count + 63u) / 64u;
  uint x = min(groups, 65535u);
  dispatchArgs[0] = x;
  dispatchArgs[1] = x == 0u ? 0u : (groups + x - 1u) / x;
  dispatchArgs[2] = 1u;
  queued[1u - pc.inQueue] = 0u;
}
