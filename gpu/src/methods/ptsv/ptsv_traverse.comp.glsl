#version 460
#extension GL_GOOGLE_include_directive : require
// One level of the traversal: one invocation per queued (triangle, cell) pair, over the cell's B
// children. A child outside the triangle's frustum is skipped, one inside it marked, the
// straddling ones appended to the next level's queue with one atomic for all of them; at level 1
// the children are samples (decideLevel1Cell()). An invocation that finds the next queue full
// decides the subtrees of the children that did not fit itself: slower, the same mask. No
// invocation depends on another's, whatever the subgroup size; the queue spreads a large
// triangle's pairs over the whole device.
layout(local_size_x = 64) in;

#include "ptsv_common.glslh"
#include "linear_invocation.glslh"

void main() {
  uint pairIndex = linearInvocation();
  if (pairIndex >= min(queued[pc.inQueue], pc.capacity)) return;
  uvec2 pair = pairs[pc.inQueue * pc.capacity + pairIndex];
  uint triangle = pair.x;
  HierarchyLevel cells = levels[pc.level];
  HierarchyLevel children = levels[pc.level - 1u];
  uvec2 cell = uvec2(pair.y % cells.size.x, pair.y / cells.size.x);
  uvec2 first = cell * cells.tile;
  uvec2 end = min(first + cells.tile, children.size);
  Frustum f = loadFrustum(triangle);
  if (pc.level == 1u) {
    decideLevel1Cell(triangle, f, cell);
    return;
  }
  // Bit i of straddling[i / 32]: child i (row-major in the cell) straddles the frustum.
  uint straddling[2] = uint[2](0u, 0u);
  uint count = 0u;
  for (uint y = first.y; y < end.y; ++y)
    for (uint x = first.x; x < end.x; ++x) {
      uint index = y * children.size.x + x;
      uint k = classifyCell(f, pc.level - 1u, index);
      if (k == kInside) mark(pc.level - 1u, index);
      if (k != kStraddles) continue;
      uint child = (y - first.y) * cells.tile.x + (x - first.x);
      straddling[child / 32u] |= 1u << (child % 32u);
      ++count;
    }
  if (count == 0u) return;
  uint next = 1u - pc.inQueue;
  uint slot = atomicAdd(queued[next], count);
  for (uint word = 0u; word < 2u; ++word)
    while (straddling[word] != 0u) {
      uint child = word * 32u + uint(findLSB(straddling[word]));
      straddling[word] &= straddling[word] - 1u;
      uvec2 c = first + uvec2(child % cells.tile.x, child / cells.tile.x);
      if (slot < pc.capacity)
        pairs[next * pc.capacity + slot] = uvec2(triangle, c.y * children.size.x + c.x);
      else
        traverseAlone(triangle, f, pc.level - 1u, c);
      ++slot;
    }
}
