#version 460
#extension GL_GOOGLE_include_directive : require
// Per triangle, its corners and light side into the triangle image, and its shadow frustum
// towards the light, classified against the root of the hierarchy: culled, marked, or queued for
// the traversal. Triangles whose plane holds the light exactly (lightSide() 0) and degenerate ones
// never occlude, and those their closed part drops (closed_part_rules.glslh) shadow nothing the
// definition needs: they get no frustum, so no work item anywhere after this pass.
layout(local_size_x = 64) in;

#define kPtsvFrustaPass
#include "ptsv_common.glslh"
#include "linear_invocation.glslh"
#define kClosedPartsBinding 18
#include "closed_part_rules.glslh"

void main() {
  uint triangle = linearInvocation();
  if (triangle >= pc.triangleCount) return;
  vec3 c[3];
  cornersOf(triangle, c);
  int side = lightSideOf(c);
  storeTriangle(triangle, c, side);
  if (side == 0 || closedPartDrops(triangle, side)) return;
  bool rewound;
  Frustum f = shadowFrustum(triangle, side, rewound);
  storeFrustum(triangle, f);
  uint k = classifyCell(f, pc.topLevel, 0u);
  if (k == kInside) mark(pc.topLevel, 0u);
  if (k != kStraddles) return;
  uint slot = atomicAdd(queued[0], 1u);
  if (slot < pc.capacity)
    pairs[slot] = uvec2(triangle, 0u);
  else
    traverseAlone(triangle, f, pc.topLevel, uvec2(0u));
}
