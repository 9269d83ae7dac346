#version 460
#extension GL_GOOGLE_include_directive : require
// Frustum tracing over the irregular z-buffer: one invocation per triangle visits the texels its
// conservative coverage meets within each active face's window (and, with reprojection, within
// its reprojected layer's) and tests the samples of their lists (testTexelSamples()); with
// reprojection the faces without samples are skipped.
layout(local_size_x = 64) in;

#include "ofts_common.glslh"
#include "linear_invocation.glslh"

// The triangle's least corner depth on the face being covered.
float faceNearest = 0.0;

void coveredTexel(uint triangle, uint cell) { testTexelSamples(triangle, cell, faceNearest); }

// The irregular z-buffer has no capacity to spare: every covered texel is visited.
const uint kWholeFaceTexels = 0xffffffffu;
void coveredFace(uint triangle, uint face) {}
// coverTriangle()'s window: the face's own layer (main() covers the layers itself).
uvec4 texelWindow(uint face) { return texelWindow(face, 0u); }

#include "light_grid_coverage.glslh"

void main() {
  uint triangle = linearInvocation();
  // coverTriangle(triangle, pc.faces), with the face's nearest depth set for coveredTexel().
  if (triangle >= pc.triangleCount || sides[triangle] == 0) return;
  vec3 d[3] = vec3[3](lightRelative(corner(triangle, 0u)), lightRelative(corner(triangle, 1u)),
                      lightRelative(corner(triangle, 2u)));
  for (uint face = 0u; face < pc.faceCount; ++face) {
    if ((pc.faces & (1u << face)) == 0u || (kThreshold > 0u && (projections[24] & (1u << face)) == 0u)) continue;
    vec3 w[3] = vec3[3](faceCoordinates(d[0], face), faceCoordinates(d[1], face), faceCoordinates(d[2], face));
    if (kDepthBound) faceNearest = nearestDepth(d, face);
    coverFace(triangle, w, face, faceLayer(texelWindow(face, 0u)));
    if (kThreshold > 0u) coverFace(triangle, w, face, reprojectedLayer(face));
  }
}
