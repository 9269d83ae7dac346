#version 460
#extension GL_GOOGLE_include_directive : require
// The samples outside the irregular z-buffer's lists (ofts_samples.comp.glsl's every-triangle
// list): one invocation per triangle tests those not yet shadowed, so that their decisions spread
// over the triangles rather than each such sample's loop over every triangle running in one
// invocation. A triangle whose plane holds the light, or that its closed part drops
// (loadListTriangle()), tests none.
layout(local_size_x = 64) in;

#include "ofts_common.glslh"
#include "linear_invocation.glslh"

void main() {
  uint triangle = linearInvocation();
  if (triangle >= pc.triangleCount || everyTriangleHead == kEmpty) return;
  loadListTriangle(triangle);
  if (listSide != 0) testListSamples(triangle, everyTriangleHead);
}
