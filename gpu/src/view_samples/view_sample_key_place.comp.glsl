#version 460
#extension GL_GOOGLE_include_directive : require
// Per cluster in key order (one invocation each): it and its boxes copied from its slot to its
// place, the level-1 nodes, and the slot told that place.
layout(local_size_x = 64) in;

#include "view_sample_key_build.glslh"
#include "linear_invocation.glslh"

void main() {
  HierarchyLevel cells = levels[1];
  uint place = linearInvocation();
  if (place >= cells.size.x) return;
  uint slot = imageLoad(sortImage, sortTexel(pc.sortIn * pc.capacity + place)).z;
  places[slot] = place;
  uvec4 c = imageLoad(slotImage, slotTexel(slot, 0u));
  sortedClusters[place] = KeyCluster(c.x, 0u, c.zw);
  for (uint i = 0u; i < kTexelsPerCell; ++i)
    imageStore(boxImage, cellTexel(cells.boxOffset + kBoxesPerCell * place, i), imageLoad(slotImage, slotTexel(slot, 1u + i)));
}
