#version 460
#extension GL_GOOGLE_include_directive : require
// Per node of an inserted triangle, its texels of the traversal's copy of the tree
// (dpsv_nodes.glslh), from the finished records, crossing ranges and depths.
layout(local_size_x = 64) in;

#include "dpsv_common.glslh"
#define kNodeQualifier writeonly
#include "dpsv_nodes.glslh"
#include "linear_invocation.glslh"

// Slot `slot` (tree-wide) as a node: the capping node of the triangle it holds, kEmpty if none.
uint slotNode(uint t, uint slot) {
  uint held = tree[t].slots[slot];
  return held == kEmpty ? kEmpty : kNodesPerRecord * held;
}

void main() {
  uint node = linearInvocation();
  uint t = node / kNodesPerRecord, k = node % kNodesPerRecord;
  if (t >= pc.triangleCount || build[t].state != kInserted) return;
  uint plane = k == 3u ? 0u : k + 1u;
  uvec2 range = k == 3u ? uvec2(build[t].rewound, 0u)
                        : uvec2(crossings[kCrossingsPerTriangle * t + 2u * k], crossings[kCrossingsPerTriangle * t + 2u * k + 1u]);
  uint above = node - 1u, kind = 2u;
  if (k == 0u) {
    uint slot = tree[t].parent, record = slot / kSlotsPerTriangle, s = slot % kSlotsPerTriangle;
    above = record == pc.triangleCount ? kEmpty : kNodesPerRecord * record + (s == kFrontSlot ? 3u : s / 2u);
    kind = record == pc.triangleCount ? 0u : (s == kFrontSlot ? 0u : s % 2u);
  }
  uvec2 children = k == 3u ? uvec2(slotNode(t, kFrontSlot), kEmpty)
                           : uvec2(slotNode(t, 2u * k), slotNode(t, 2u * k + 1u));
  imageStore(nodes, nodeTexel(node, 0u),
             uvec4(tree[t].subtreeDepth[k], floatBitsToUint(tree[t].outer[plane]), children));
  imageStore(nodes, nodeTexel(node, 1u), floatBitsToUint(tree[t].planes[plane]));
  imageStore(nodes, nodeTexel(node, 2u), uvec4(range, above, kind));
}
