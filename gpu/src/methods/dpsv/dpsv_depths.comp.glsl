#version 460
#extension GL_GOOGLE_include_directive : require
// Per inserted triangle, its depth bound into every node above it: each node then holds the least
// depth of the triangles under it, by which the traversal skips the nodes beyond a sample. An
// ancestor already at or below the bound has it from the triangle that lowered it, which goes up
// too; the result is the minimum, whatever the order. And its crossing range into every edge node
// whose intersection child it is under: the traversal skips that child for samples whose ray
// crosses the node's plane outside the range. Maxima too, whatever the order.
layout(local_size_x = 64) in;

#include "dpsv_common.glslh"
#include "linear_invocation.glslh"

// Triangle t into the crossing range of edge node k of `above`, t under its intersection child:
// the exact plane takes values within the bound of the computed ones at t's corners, so at any point
// of t within [low, high] with low <= 0 <= high, and t is no nearer the light than its depth
// bound (1 for a directional light); 1e-4 covers the rounding of the quotient.
void widenCrossings(uint t, uint above, uint k) {
  vec4 plane = tree[above].planes[k + 1u];
  float bound = tree[above].outer[k + 1u];
  float low = 0.0, high = 0.0;
  for (uint i = 0u; i < 3u; ++i) {
    float v = planeValue(plane, corner(t, i));
    low = min(low, v - bound);
    high = max(high, v + bound);
  }
  float near = pc.light.w != 0.0 ? build[t].depth : 1.0;
  float infinity = 1.0 / 0.0;
  float reach = near > 0.0 ? (1.0 + 1e-4) / near : infinity;
  atomicMax(crossings[kCrossingsPerTriangle * above + 2u * k], floatBitsToUint(near > 0.0 ? abs(low) * reach : infinity));
  atomicMax(crossings[kCrossingsPerTriangle * above + 2u * k + 1u], floatBitsToUint(near > 0.0 ? high * reach : infinity));
}

void main() {
  uint t = linearInvocation();
  if (t >= pc.triangleCount || build[t].state != kInserted) return;
  uint depth = floatBitsToUint(build[t].depth);
  for (uint k = 0u; k < kNodesPerRecord; ++k) atomicMin(tree[t].subtreeDepth[k], depth);
  bool lowering = true;
  uint slot = tree[t].parent;
  while (slot / kSlotsPerTriangle != pc.triangleCount) {
    uint above = slot / kSlotsPerTriangle;
    // Slots 2k and 2k + 1 hang under edge node k, the front slot under the capping node (3), and
    // every node under the ones before it of the same triangle.
    uint s = slot % kSlotsPerTriangle;
    uint last = s == kFrontSlot ? 3u : s / 2u;
    if (lowering) {
      bool lowered = false;
      for (uint k = 0u; k <= last; ++k) lowered = atomicMin(tree[above].subtreeDepth[k], depth) > depth || lowered;
      lowering = lowered;
    }
    if (s != kFrontSlot && s % 2u == 0u) widenCrossings(t, above, s / 2u);
    slot = tree[above].parent;
  }
}
