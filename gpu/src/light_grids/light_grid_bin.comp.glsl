#version 460
#extension GL_GOOGLE_include_directive : require
// Conservative binning (light_grid.hpp): one invocation per triangle appends it to the list of
// every texel of every face its coverage (light_grid_coverage.glslh) may meet, unless its closed
// part drops it. It reserves the nodes of a run of texels with one atomic: an atomic per texel on
// the one counter made the stage slow and its time swing with the load.
layout(local_size_x = 64) in;

#include "light_grid.glslh"
#include "light_grid_lists.glslh"
#include "light_grid_coverage_bounds.glslh"
#include "exact_orientation.glslh"
#define kClosedPartsBinding 7
#include "closed_part_rules.glslh"
#include "linear_invocation.glslh"

// Node `node` (reserved in `appended`) holds `triangle` in the list of `cell`, if it fits.
void store(uint node, uint triangle, uint cell) {
  if (node < pc.capacity) nodes[node] = uvec2(triangle, atomicExchange(heads[cell], node));
  else atomicOr(overflowed[cell >> 5u], 1u << (cell & 31u));
}

// The run's kept texels in the order of the bits, so the lists' order (which the lookups' work
// follows) is that of appending one texel at a time.
void coveredTexels(uint triangle, uint cell, uint kept) {
  uint node = atomicAdd(appended, uint(bitCount(kept)));
  for (uint k = kept; k != 0u; k &= k - 1u) store(node++, triangle, cell + uint(findLSB(k)));
}

// A triangle covering more texels of a face goes to the face's own list instead.
const uint kWholeFaceTexels = 256u;
void coveredFace(uint triangle, uint face, GridLayer g, uvec2 first, uvec2 last) {
  store(atomicAdd(appended, 1u), triangle, faceListIndex(face));
}

#include "light_grid_coverage.glslh"

void main() {
  uint triangle = linearInvocation();
  if (triangle >= pc.triangleCount || closedPartDrops(triangle, sides[triangle]) || sides[triangle] == 0) return;
  vec3 d[3] = vec3[3](lightRelative(corner(triangle, 0u)), lightRelative(corner(triangle, 1u)),
                      lightRelative(corner(triangle, 2u)));
  GridLayer g = faceLayer(uvec4(0u, 0u, pc.size - 1u, pc.size - 1u));
  for (uint face = 0u; face < pc.faceCount; ++face) {
    if ((pc.faces & (1u << face)) == 0u) continue;
    vec3 w[3] = vec3[3](faceCoordinates(d[0], face), faceCoordinates(d[1], face), faceCoordinates(d[2], face));
    coverFace(triangle, w, face, g);
  }
}
