#version 460
#extension GL_GOOGLE_include_directive : require
// Conservative binning (light_grid.hpp): one invocation per triangle appends it to the list of
// every texel of every face that coverFace() of light_grid_coverage.glslh would pass to
// coveredTexel() (the same range, edges and texel test), unless its closed part drops it. It tests a
// row's texels 32 at a time and reserves the nodes of those it keeps with one atomic: an atomic
// per texel on the one counter made the stage slow and its time swing with the load.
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

// A triangle covering more texels of a face goes to the face's own list instead.
const uint kWholeFaceTexels = 256u;

void main() {
  uint triangle = linearInvocation();
  if (triangle >= pc.triangleCount || closedPartDrops(triangle, sides[triangle]) || sides[triangle] == 0) return;
  vec3 d[3] = vec3[3](lightRelative(corner(triangle, 0u)), lightRelative(corner(triangle, 1u)),
                      lightRelative(corner(triangle, 2u)));
  GridLayer g = faceLayer(uvec4(0u, 0u, pc.size - 1u, pc.size - 1u));
  for (uint face = 0u; face < pc.faceCount; ++face) {
    if ((pc.faces & (1u << face)) == 0u) continue;
    vec3 w[3] = vec3[3](faceCoordinates(d[0], face), faceCoordinates(d[1], face), faceCoordinates(d[2], face));
    uvec2 first, last;
    if (!coverageRange(w, g, first, last)) continue;
    uvec2 extent = last - first + 1u;
    uint texels = extent.x * extent.y;
    if (texels > kWholeFaceTexels) {
      store(atomicAdd(appended, 1u), triangle, faceListIndex(face));
      continue;
    }
    vec3 n[3];
    float reach[3];
    bool wedge;
    coverageEdges(w, g, n, reach, wedge);
    // A row's texels 32 at a time: tested first, then appended in the same order as one by one
    // (the lists' order, which the lookups' work follows, unchanged).
    for (uint y = first.y; y <= last.y; ++y)
      for (uint x0 = first.x; x0 <= last.x; x0 += 32u) {
        uint x1 = min(last.x, x0 + 31u);
        uint kept = 0u;
        for (uint x = x0; x <= x1; ++x)
          if (!texelSeparated(n, reach, wedge, g, uvec2(x, y))) kept |= 1u << (x - x0);
        if (kept == 0u) continue;
        uint node = atomicAdd(appended, uint(bitCount(kept)));
        for (uint x = x0; x <= x1; ++x)
          if ((kept & (1u << (x - x0))) != 0u) store(node++, triangle, g.cells + cellIndex(face, uvec2(x, y)));
      }
  }
}
