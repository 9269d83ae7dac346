#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
// The TOP tree of every present triangle in rounds (dpsv_insert.glslh), a dispatch per listed
// round (pc.round below pc.listedRounds) and one for the rest. A listed round goes over its list of
// triangles in as many work groups as the list needs: each claims the slot it asked for in the
// round before, if it did, and, not inserted, asks again; those that ask are listed for the next
// round. The last dispatch, in one work group, goes on the same way over the lists, a round between
// barriers, until none asks (going over every triangle instead, the Conference room's 115 rounds
// after the listed ones took a quarter of its build, docs/PERFORMANCE.md). BuildState.order is a
// fixed pseudo-random permutation of the triangles, as PSV inserts in random order (nearest first
// made the tree twice as deep per sample on the anchor scene, docs/PERFORMANCE.md); the tree is the
// one inserting the triangles one by one in that order builds, whatever the timing of the
// invocations and the number of work groups: the same scene and light give the same tree, bit for
// bit. One shader for both, so that lavapipe compiles the walk once.
layout(local_size_x = 64) in;  // kRoundGroupSize

#define kTreeQualifier coherent
#include "dpsv_common.glslh"
#include "dpsv_rounds.glslh"
#include "dpsv_insert.glslh"

shared uint pendingCount[2];  // of the last dispatch's lists, by the round's parity

void main() {
  bool listed = pc.round < pc.listedRounds;
  uint lane = gl_LocalInvocationID.x;
  if (!listed) {
    if (lane == 0u) {
      pendingCount[pc.round % 2u] = roundLists[pc.round].count;
      pendingCount[(pc.round + 1u) % 2u] = 0u;
    }
    barrier();
  }
  for (uint round = pc.round;; ++round) {
    uint count = listed ? roundLists[round].count : pendingCount[round % 2u];
    uint stride = listed ? gl_NumWorkGroups.x * kRoundGroupSize : kRoundGroupSize;
    for (uint i = listed ? gl_GlobalInvocationID.x : lane; i < count; i += stride) {
      uint t = pendingTriangle(round, i);
      if (build[t].state == kAsking && claim(t)) continue;
      if (!ask(t, round)) continue;
      uint next = (round + 1u) % 2u;
      if (listed) listPending(t, round + 1u);
      else pendingTriangles[next * pc.triangleCount + atomicAdd(pendingCount[next], 1u)] = t;
    }
    if (listed) return;
    memoryBarrierBuffer();
    memoryBarrierShared();
    barrier();
    // Every invocation has read the round's count: it is reset for the list of round + 2.
    if (lane == 0u) pendingCount[round % 2u] = 0u;
    memoryBarrierShared();
    barrier();
    if (pendingCount[(round + 1u) % 2u] == 0u) return;
  }
}
