#version 460
#extension GL_GOOGLE_include_directive : require
// The parts' rectangles (with reprojection and kSplit > 1): each heat texel over the threshold
// widens the rectangle of its part, one of kSplit x kSplit equal parts of its face's rectangle of
// such texels (ofts_projections.comp.glsl's), so that lists long far apart on a face each get a
// layer of fine texels (reprojectedLayer()).
layout(local_size_x = 8, local_size_y = 8) in;

#include "ofts_common.glslh"

void main() {
  uvec3 id = gl_GlobalInvocationID;
  if (id.x >= kHeatSize || id.y >= kHeatSize || id.z >= pc.faceCount) return;
  uint face = id.z;
  if (heat[(face * kHeatSize + id.y) * kHeatSize + id.x] <= kThreshold) return;
  // The face's rectangle holds this texel: first <= id.xy <= last.
  uvec2 first = uvec2(projections[2u * face], projections[2u * face + 1u]);
  uvec2 last = uvec2(projections[12u + 2u * face], projections[12u + 2u * face + 1u]);
  uvec2 part = (id.xy - first) * kSplit / (last - first + 1u);
  uint base = partRectangle(kSplit * part.y + part.x);
  atomicMin(projections[base + 2u * face], id.x);
  atomicMin(projections[base + 2u * face + 1u], id.y);
  atomicMax(projections[base + 12u + 2u * face], id.x);
  atomicMax(projections[base + 12u + 2u * face + 1u], id.y);
}
