#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require
// hssv's edge clusters (hssv_edge_clusters.hpp), first kernel: one invocation per cluster. A
// bounded cluster whose two boxes of oriented planes prove that every one of those planes faces
// the light alike holds no silhouette edge and is left out; every other cluster is appended to
// the list that hssv_clusters.comp.glsl's indirect dispatch goes through, each subgroup's with one
// atomicAdd, whatever the subgroup size. The dispatch's x is min(length, maxWorkGroups): each
// subgroup adds min(first + n, M) - min(first, M) for the n entries it appends from `first`, and
// those amounts sum to min(length, M) in whatever order the subgroups add them (the intervals
// [first, first + n) tile [0, length)).
layout(local_size_x = 64) in;

// Per bounded cluster the box of its q0 planes (min, max), then of its q1 planes.
layout(set = 0, binding = 0, std430) readonly buffer Bounds { vec4 bounds[]; };
layout(set = 0, binding = 1, std430) writeonly buffer List { uint list[]; };
// (0, 1, 1, 0) before the dispatch
layout(set = 0, binding = 2, std430) buffer Header {
  uvec3 dispatchSize;  // VkDispatchIndirectCommand of the second kernel
  uint listLength;
};

#include "methods/hssv/hssv_cluster_list_constants.h"

#include "linear_invocation.glslh"

// The sign that facing(plane, pc.light) certainly has for every plane in [lo, hi] (+1, -1), or 0:
// facing()'s four products and three sums, in its order and rounded alike, on the bound's corners
// give low <= s <= high for every such plane's sum s (hssv_edge_clusters.hpp writes out why).
int boxFacing(vec4 lo, vec4 hi) {
  precise vec4 a = lo * pc.light;
  precise vec4 b = hi * pc.light;
  precise float low = min(a.x, b.x);
  low = low + min(a.y, b.y);
  low = low + min(a.z, b.z);
  low = low + min(a.w, b.w);
  precise float high = max(a.x, b.x);
  high = high + max(a.y, b.y);
  high = high + max(a.z, b.z);
  high = high + max(a.w, b.w);
  return int(low > 0.0) - int(high < 0.0);
}

void main() {
  uint cluster = linearInvocation();
  bool kept = cluster < pc.clusterCount;
  if (kept && cluster < pc.boundedClusters) {
    int f = boxFacing(bounds[4 * cluster], bounds[4 * cluster + 1]);
    kept = f == 0 || f != boxFacing(bounds[4 * cluster + 2], bounds[4 * cluster + 3]);
  }
  uvec4 ballot = subgroupBallot(kept);
  uint n = subgroupBallotBitCount(ballot);
  uint first = 0;
  if (n != 0 && subgroupElect()) {
    first = atomicAdd(listLength, n);
    atomicAdd(dispatchSize.x, min(first + n, pc.maxWorkGroups) - min(first, pc.maxWorkGroups));
  }
  first = subgroupBroadcastFirst(first);
  if (kept) list[first + subgroupBallotExclusiveBitCount(ballot)] = cluster;
}
