#version 460
#extension GL_GOOGLE_include_directive : require
// The TOP tree of every present triangle in rounds (dpsv_insert.glslh), a dispatch per listed
// round (pc.round below pc.listedRounds) and one for the rest. A listed round goes over its list of
// triangles in as many work groups as the list needs: each claims the slot it asked for in the
// round before, if it did, and, not inserted, asks again; those that ask are listed for the next
// round. The last dispatch, in one work group, goes on over every triangle the same way, a round
// between barriers, until none asks. BuildState.order is a fixed pseudo-random permutation of the
// triangles, as PSV inserts in random order (nearest first made the tree twice as deep per sample
// on the anchor scene, docs/PERFORMANCE.md); the tree is the one inserting the triangles one by
// one in that order builds, whatever the timing of the invocations and the number of work groups:
// the same scene and light give the same tree, bit for bit. One shader for both, so that
// lavapipe compiles the walk once.
layout(local_size_x = 64) in;  // kRoundGroupSize

#define kTreeQualifier coherent
#include "dpsv_common.glslh"
#include "dpsv_insert.glslh"
#include "dpsv_rounds.glslh"

shared uint asking[2];  // of the last dispatch's rounds, by parity

void main() {
  bool listed = pc.round < pc.listedRounds;
  uint lane = gl_LocalInvocationID.x;
  if (!listed) {
    if (lane == 0u) asking[0] = asking[1] = 0u;
    barrier();
  }
  for (uint round = pc.round;; ++round) {
    uint count = listed ? roundLists[round].count : pc.triangleCount;
    uint stride = listed ? gl_NumWorkGroups.x * kRoundGroupSize : kRoundGroupSize;
    for (uint i = listed ? gl_GlobalInvocationID.x : lane; i < count; i += stride) {
      uint t = listed ? pendingTriangle(round, i) : i;
      uint state = build[t].state;
      if (state == kAsking && claim(t)) continue;
      if (state != kAsking && state != kPending) continue;
      if (!ask(t, round)) continue;
      if (!listed) atomicAdd(asking[round % 2u], 1u);
      else if (round + 1u < pc.listedRounds) listPending(t, round + 1u);
    }
    if (listed) return;
    memoryBarrierBuffer();
    memoryBarrierShared();
    barrier();
    bool done = asking[round % 2u] == 0u;
    // Every invocation has read the count before it is reset for round + 2.
    barrier();
    if (done) return;
    if (lane == 0u) asking[round % 2u] = 0u;
  }
}
