#version 460
#extension GL_GOOGLE_include_directive : require
// Conservative binning (light_grid.hpp): one invocation per triangle appends it to the list of
// every texel its coverage (light_grid_coverage.glslh) may meet, unless its closed part drops it.
layout(local_size_x = 64) in;

#include "light_grid.glslh"
#include "light_grid_lists.glslh"
#include "light_grid_coverage_bounds.glslh"
#include "exact_orientation.glslh"
#define kClosedPartsBinding 7
#include "closed_part_rules.glslh"
#include "linear_invocation.glslh"

void coveredTexel(uint triangle, uint cell) {
  uint node = atomicAdd(appended, 1u);
  if (node < pc.capacity) nodes[node] = uvec2(triangle, atomicExchange(heads[cell], node));
  else atomicOr(overflowed[cell >> 5u], 1u << (cell & 31u));
}

// A triangle covering many texels of a face goes to the face's own list instead.
const uint kWholeFaceTexels = 256u;
void coveredFace(uint triangle, uint face, GridLayer g, uvec2 first, uvec2 last) {
  coveredTexel(triangle, faceListIndex(face));
}

uvec4 texelWindow(uint face) { return uvec4(0u, 0u, pc.size - 1u, pc.size - 1u); }

#include "light_grid_coverage.glslh"

void main() {
  uint triangle = linearInvocation();
  if (triangle < pc.triangleCount && !closedPartDrops(triangle, sides[triangle])) coverTriangle(triangle, pc.faces);
}
