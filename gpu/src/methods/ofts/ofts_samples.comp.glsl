#version 460
#extension GL_GOOGLE_include_directive : require
// The irregular z-buffer: each G-buffer sample joins the list of its light-space texel (in its
// face's first reprojected layer it falls in), or of every texel its error box meets, the
// nodes beyond its first from the pool (all or none: a sample they do not fit joins the
// every-triangle list, as does one outside the lists' reach); it widens that layer's window of texels with samples (the tight fit the traversal is
// restricted to) and raises its texels' farthest depth (an upper bound of its exact position's).
layout(local_size_x = 8, local_size_y = 8) in;

#include "ofts_common.glslh"

// Sample s is tested by every triangle (ofts_every_triangle.comp.glsl).
void testsEveryTriangle(uint s, ivec2 pixel) {
  imageStore(next, pixel, uvec4(atomicExchange(everyTriangleHead, s)));
  countWork(kEveryTriangleSum, 1u);
}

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
  uvec2 first, last;
  if (!listed(w, face, position.w, first, last)) {
    testsEveryTriangle(s, pixel);
    return;
  }
  uint cells = 0u, layer = 0u;
  if (kThreshold > 0u) {
    vec2 uv = w.xy / w.z;
    for (uint r = 0u; r < kRectangles; ++r) {
      GridLayer g = reprojectedLayer(face, r);
      if (inLayer(g, uv, w, position.w)) {
        first = layerTexelOf(g, uv);
        last = first;
        cells = g.cells;
        layer = 1u + r;
        break;
      }
    }
  }
  uvec2 span = last - first + 1u;
  uint extra = span.x * span.y - 1u, taken = 0u;
  if (extra > 0u) {
    taken = atomicAdd(poolTaken, extra);
    if (taken + extra > pc.capacity) {
      testsEveryTriangle(s, pixel);
      countWork(kPoolFullSum, 1u);
      return;
    }
    countWork(kPoolNodesSum, extra);
  }
  // The exact sample's depth is within its error of the float point's (sqrt 3 of it along a
  // direction).
  float depthError = pc.faceCount == 1u ? 1.74 * position.w : position.w;
  uint farthest = ~orderedDepth(lightDepth(d, face) + depthError);
  for (uint y = first.y; y <= last.y; ++y)
    for (uint x = first.x; x <= last.x; ++x) {
      uint cell = cells + cellIndex(face, uvec2(x, y));
      if (x == first.x && y == first.y) {
        imageStore(next, pixel, uvec4(imageAtomicExchange(heads, headTexel(cell, 0u), s)));
      } else {
        pool[taken] = uvec2(s, imageAtomicExchange(heads, headTexel(cell, 0u), sampleCount() + taken));
        ++taken;
      }
      if (kDepthBound) imageAtomicMin(heads, headTexel(cell, 1u), farthest);
    }
  uint l = 24u * layer;
  atomicMin(windows[l + 2u * face], first.x);
  atomicMin(windows[l + 2u * face + 1u], first.y);
  atomicMax(windows[l + 12u + 2u * face], last.x);
  atomicMax(windows[l + 12u + 2u * face + 1u], last.y);
}
