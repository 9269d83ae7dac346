#version 460
#extension GL_GOOGLE_include_directive : require
// The irregular z-buffer: each G-buffer sample joins the list of its light-space texel and widens
// its face's window of texels with samples (the tight fit the traversal is restricted to), and
// raises its texel's farthest depth.
layout(local_size_x = 8, local_size_y = 8) in;

#include "ofts_common.glslh"

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(positions);
  if (any(greaterThanEqual(pixel, size))) return;
  uint s = uint(pixel.y * size.x + pixel.x);
  if (imageLoad(triangles, pixel).r == kNoHit) return;
  vec3 d = lightRelative(imageLoad(positions, pixel).xyz);
  uint face = faceOf(d);
  vec3 w = faceCoordinates(d, face);
  if (projectionError(w) > 0.5 * pc.margin || (pc.faces & (1u << face)) == 0u) {
    next[s] = kEverything;
    return;
  }
  uvec2 texel = texelOf(w.xy / w.z);
  uint cell = cellIndex(face, texel);
  next[s] = atomicExchange(heads[headIndex(cell)], s);
  if (kDepthBound) atomicMin(heads[farthestIndex(cell)], ~orderedDepth(lightDepth(d, face)));
  atomicMin(windows[2u * face], texel.x);
  atomicMin(windows[2u * face + 1u], texel.y);
  atomicMax(windows[12u + 2u * face], texel.x);
  atomicMax(windows[12u + 2u * face + 1u], texel.y);
}
