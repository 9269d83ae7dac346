#version 460
#extension GL_GOOGLE_include_directive : require
// Frustum tracing over the irregular z-buffer: one invocation per triangle visits the texels its
// conservative coverage meets within each active face's window (and, with reprojection, within
// each of its reprojected layers') and tests the samples of their lists (testTexelSamples()); a coverage
// of more than a tile's texels goes to the tile queue instead, tile by tile (ofts_common.glslh:
// load balance), walked here only where the queue is full. With reprojection the faces without
// samples are skipped. A triangle its closed part drops (loadListTriangle()) is not traversed.
layout(local_size_x = 64) in;

#include "ofts_common.glslh"
#include "linear_invocation.glslh"
#include "light_grid_coverage_bounds.glslh"
#include "ofts_tile.glslh"

// The triangle's least corner depth on the face being covered.
float faceNearest = 0.0;

void coveredTexels(uint triangle, uint cell, uint kept) {
  for (uint k = kept; k != 0u; k &= k - 1u) testTexelSamples(triangle, cell + uint(findLSB(k)), faceNearest);
}

const uint kWholeFaceTexels = kTileSide * kTileSide;
void coveredFace(uint triangle, uint face, GridLayer g, uvec2 first, uvec2 last) {
  uint layer = layerOf(g);
  for (uint y = first.y; y <= last.y; y += kTileSide)
    for (uint x = first.x; x <= last.x; x += kTileSide) {
      uvec2 lo = uvec2(x, y), hi = min(lo + (kTileSide - 1u), last);
      uint entry = atomicAdd(tileDispatch.w, 1u);
      if (entry < kTileCapacity) {
        tiles[entry] = uvec4(triangle, face | (layer << 3u), lo.x | (lo.y << 16u), hi.x | (hi.y << 16u));
        atomicMax(tileDispatch.x, entry + 1u);
      } else {
        walkTexels(triangle, face, g, lo, hi, 0u, 1u);
      }
    }
}

#include "light_grid_coverage.glslh"

void main() {
  uint triangle = linearInvocation();
  // Every face of pc.faces, with the face's nearest depth set for coveredTexels().
  if (triangle >= pc.triangleCount) return;
  loadListTriangle(triangle);
  if (listSide == 0) return;
  vec3 d[3] = vec3[3](lightRelative(listCorners[0]), lightRelative(listCorners[1]), lightRelative(listCorners[2]));
  for (uint face = 0u; face < pc.faceCount; ++face) {
    if ((pc.faces & (1u << face)) == 0u || (kThreshold > 0u && (projections[24] & (1u << face)) == 0u)) continue;
    vec3 w[3] = vec3[3](faceCoordinates(d[0], face), faceCoordinates(d[1], face), faceCoordinates(d[2], face));
    if (kDepthBound) faceNearest = nearestDepth(d, face);
    coverFace(triangle, w, face, faceLayer(texelWindow(face, 0u)));
    if (kThreshold > 0u)
      for (uint r = 0u; r < kRectangles; ++r) coverFace(triangle, w, face, reprojectedLayer(face, r));
  }
}
