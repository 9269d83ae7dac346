#version 460
#extension GL_GOOGLE_include_directive : require
// Frustum tracing over the irregular z-buffer: one invocation per triangle visits the texels its
// conservative coverage meets within each active face's window and tests the samples of their
// lists (testTexelSamples()).
layout(local_size_x = 64) in;

#include "ofts_common.glslh"
#include "linear_invocation.glslh"

// The triangle's least corner depth per face.
float nearest[6];

void coveredTexel(uint triangle, uint cell) { testTexelSamples(triangle, cell, nearest[cell / (pc.size * pc.size)]); }

// The irregular z-buffer has no capacity to spare: every covered texel is visited.
const uint kWholeFaceTexels = 0xffffffffu;
void coveredFace(uint triangle, uint face) {}

#include "light_grid_coverage.glslh"

void main() {
  uint triangle = linearInvocation();
  if (triangle >= pc.triangleCount) return;
  if (kDepthBound) {
    vec3 d[3] = vec3[3](lightRelative(corner(triangle, 0u)), lightRelative(corner(triangle, 1u)),
                        lightRelative(corner(triangle, 2u)));
    for (uint face = 0u; face < pc.faceCount; ++face) nearest[face] = nearestDepth(d, face);
  }
  coverTriangle(triangle, pc.faces);
}
