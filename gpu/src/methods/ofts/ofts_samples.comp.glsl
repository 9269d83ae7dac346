#version 460
#extension GL_GOOGLE_include_directive : require
// The irregular z-buffer: each G-buffer sample joins the list of its light-space texel (in its
// face's reprojected layer where it falls in it) and widens that layer's window of texels with
// samples (the tight fit the traversal is restricted to), and raises its texel's farthest depth
// (an upper bound of its exact position's).
layout(local_size_x = 8, local_size_y = 8) in;

#include "ofts_common.glslh"

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(positions);
  if (any(greaterThanEqual(pixel, size))) return;
  uint s = uint(pixel.y * size.x + pixel.x);
  if (imageLoad(triangles, pixel).r == kNoHit) return;
  vec4 position = imageLoad(positions, pixel);
  vec3 d = lightRelative(position.xyz);
  uint face = faceOf(d);
  vec3 w = faceCoordinates(d, face);
  if (!listed(w, face, position.w)) {
    next[s] = kEverything;
    return;
  }
  vec2 uv = w.xy / w.z;
  uvec2 texel = texelOf(uv);
  uint cell = cellIndex(face, texel), layer = 0u;
  if (kThreshold > 0u) {
    GridLayer g = reprojectedLayer(face);
    if (inLayer(g, uv, w, position.w)) {
      texel = layerTexelOf(g, uv);
      cell = g.cells + cellIndex(face, texel);
      layer = 1u;
    }
  }
  next[s] = atomicExchange(heads[headIndex(cell)], s);
  // The exact sample's depth is within its error of the float point's (sqrt 3 of it along a
  // direction).
  float depthError = pc.faceCount == 1u ? 1.74 * position.w : position.w;
  if (kDepthBound) atomicMin(heads[farthestIndex(cell)], ~orderedDepth(lightDepth(d, face) + depthError));
  uint l = 24u * layer;
  atomicMin(windows[l + 2u * face], texel.x);
  atomicMin(windows[l + 2u * face + 1u], texel.y);
  atomicMax(windows[l + 12u + 2u * face], texel.x);
  atomicMax(windows[l + 12u + 2u * face + 1u], texel.y);
}
