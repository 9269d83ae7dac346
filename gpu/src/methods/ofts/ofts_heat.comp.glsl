#version 460
#extension GL_GOOGLE_include_directive : require
// The heat map (with reprojection): each G-buffer sample that the irregular z-buffer lists counts
// in its heat texel of its face.
layout(local_size_x = 8, local_size_y = 8) in;

#include "ofts_common.glslh"

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(positions))) || imageLoad(triangles, pixel).r == kNoHit) return;
  vec4 position = imageLoad(positions, pixel);
  vec3 d = lightRelative(position.xyz);
  uint face = faceOf(d);
  vec3 w = faceCoordinates(d, face);
  uvec2 first, last;
  if (!listed(w, face, position.w, first, last)) return;
  uvec2 texel = heatTexelOf(w.xy / w.z);
  atomicAdd(heat[(face * kHeatSize + texel.y) * kHeatSize + texel.x], 1u);
}
