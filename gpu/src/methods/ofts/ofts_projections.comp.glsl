#version 460
#extension GL_GOOGLE_include_directive : require
// The projections (with reprojection): per face the rectangle of heat texels holding more than
// kThreshold samples (its reprojected layer, reprojectedLayer()), and the faces holding samples
// (the second culling stage: the traversal skips the others).
layout(local_size_x = 8, local_size_y = 8) in;

#include "ofts_common.glslh"

void main() {
  uvec3 id = gl_GlobalInvocationID;
  if (id.x >= kHeatSize || id.y >= kHeatSize || id.z >= pc.faceCount) return;
  uint face = id.z, count = heat[(face * kHeatSize + id.y) * kHeatSize + id.x];
  if (count == 0u) return;
  atomicOr(projections[24], 1u << face);
  if (count <= kThreshold) return;
  atomicMin(projections[2u * face], id.x);
  atomicMin(projections[2u * face + 1u], id.y);
  atomicMax(projections[12u + 2u * face], id.x);
  atomicMax(projections[12u + 2u * face + 1u], id.y);
}
