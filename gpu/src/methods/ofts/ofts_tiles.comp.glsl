#version 460
#extension GL_GOOGLE_include_directive : require
// The traversal's queued tiles (ofts_common.glslh: Tiles): one work group per tile of a large
// triangle's coverage, its invocations sharing the tile's texels.
layout(local_size_x = 64) in;

#include "ofts_common.glslh"
#include "light_grid_coverage_bounds.glslh"
#include "ofts_tile.glslh"

void main() {
  uvec4 tile = tiles[gl_WorkGroupID.x];
  loadListTriangle(tile.x);
  uint face = tile.y & 7u;
  uint layer = tile.y >> 3u;
  GridLayer g = layer == 0u ? faceLayer(texelWindow(face, 0u)) : reprojectedLayer(face, layer - 1u);
  walkTexels(tile.x, face, g, uvec2(tile.z & 0xffffu, tile.z >> 16u), uvec2(tile.w & 0xffffu, tile.w >> 16u),
             gl_LocalInvocationID.x, gl_WorkGroupSize.x);
}
