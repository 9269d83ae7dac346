#version 460
#extension GL_GOOGLE_include_directive : require
// hssv's silhouette over its edge clusters (hssv_edge_clusters.hpp): a work group per cluster of
// 64 slots. A bounded cluster whose two boxes of oriented planes prove that every one of those
// planes faces the light alike holds no silhouette edge and is skipped whole; in every other
// cluster each slot's edge instance is tested as cssv's kernel tests it (appendSilhouetteCopies()), appending
// |m| encoded copies (instance << 1 | m < 0) for SilhouetteVolume to draw.
layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Instances { uvec4 instances[]; };  // A, B, first opposite, count
layout(set = 0, binding = 1, std430) readonly buffer Opposites { ivec2 opposites[]; };  // triangle, order sign
layout(set = 0, binding = 2, std430) readonly buffer Planes { vec4 planes[]; };
layout(set = 0, binding = 3, std430) readonly buffer Slots { uint slots[]; };    // instance per slot, ~0u: none
// Per bounded cluster the box of its q0 planes (min, max), then of its q1 planes.
layout(set = 0, binding = 4, std430) readonly buffer Bounds { vec4 bounds[]; };
layout(set = 0, binding = 5, std430) buffer Command { uint command[]; };  // VkDrawIndirectCommand
layout(set = 0, binding = 6, std430) writeonly buffer Copies { uint copies[]; };

#include "methods/hssv/hssv_clusters_constants.h"

#include "linear_invocation.glslh"
#include "shadow_volume_math.glslh"
#include "edge_multiplicity.glslh"
#include "silhouette_copies.glslh"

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
  uint slot = linearInvocation();
  uint cluster = slot / gl_WorkGroupSize.x;
  if (cluster >= pc.clusterCount) return;
  if (cluster < pc.boundedClusters) {
    int f = boxFacing(bounds[4 * cluster], bounds[4 * cluster + 1]);
    if (f != 0 && f == boxFacing(bounds[4 * cluster + 2], bounds[4 * cluster + 3])) return;
  }
  uint i = slots[slot];
  if (i == 0xFFFFFFFFu) return;
  appendSilhouetteCopies(i);
}
