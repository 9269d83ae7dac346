#version 460
#extension GL_GOOGLE_include_directive : require
// The irregular z-buffer: each G-buffer sample joins the list of its light-space texel (in its
// face's first reprojected layer it falls in), or of every texel its error box meets, or, where
// the box reaches past its face, of the box's texels on that face and on the neighbours across
// the edges it reaches (crossingFaces()), the nodes beyond its first from the pool (all or none: a
// sample they do not fit joins the every-triangle list, as does one outside the lists' reach); it
// widens each of its layers' windows of texels with samples (the tight fit the traversal is
// restricted to) and raises its texels' farthest depth (an upper bound of its exact position's).
layout(local_size_x = 8, local_size_y = 8) in;

#include "ofts_common.glslh"

// Sample s is tested by every triangle (ofts_every_triangle.comp.glsl).
void testsEveryTriangle(uint s, ivec2 pixel) {
  imageStore(next, pixel, uvec4(atomicExchange(everyTriangleHead, s)));
  countWork(kEveryTriangleSum, 1u);
}

// Takes `extra` nodes of the pool for sample s, the first returned in `taken`; false (and s tests
// every triangle) where they do not fit.
bool takeNodes(uint s, ivec2 pixel, uint extra, out uint taken) {
  taken = 0u;
  if (extra == 0u) return true;
  if (extra > kMostNodes) {
    testsEveryTriangle(s, pixel);
    return false;
  }
  taken = atomicAdd(poolTaken, extra);
  if (taken + extra > pc.capacity) {
    testsEveryTriangle(s, pixel);
    countWork(kPoolFullSum, 1u);
    return false;
  }
  countWork(kPoolNodesSum, extra);
  return true;
}

// Sample s in the lists of texels first to last of `face` in the layer from `cells` on (l: 24 times
// the layer), the first of them through its own link where `head`, every other one a pool node
// from `taken` on; their farthest depths raised to `farthest`, the face's window widened.
void listOn(uint s, ivec2 pixel, uint face, uint cells, uint l, uvec2 first, uvec2 last, bool head,
            inout uint taken, uint farthest) {
  for (uint y = first.y; y <= last.y; ++y)
    for (uint x = first.x; x <= last.x; ++x) {
      uint cell = cells + cellIndex(face, uvec2(x, y));
      if (head && x == first.x && y == first.y) {
        imageStore(next, pixel, uvec4(imageAtomicExchange(heads, headTexel(cell, 0u), s)));
      } else {
        pool[taken] = uvec2(s, imageAtomicExchange(heads, headTexel(cell, 0u), sampleCount() + taken));
        ++taken;
      }
      if (kDepthBound) imageAtomicMin(heads, headTexel(cell, 1u), farthest);
    }
  atomicMin(windows[l + 2u * face], first.x);
  atomicMin(windows[l + 2u * face + 1u], first.y);
  atomicMax(windows[l + 12u + 2u * face], last.x);
  atomicMax(windows[l + 12u + 2u * face + 1u], last.y);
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
  // The exact sample's depth is within its error of the float point's (sqrt 3 of it along a
  // direction).
  float depthError = pc.faceCount == 1u ? 1.74 * position.w : position.w;
  uvec2 first, last;
  if (listed(w, face, position.w, first, last)) {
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
    uint taken;
    if (!takeNodes(s, pixel, span.x * span.y - 1u, taken)) return;
    countWork(kWideBoxSum, any(greaterThan(span, uvec2(4u))) ? 1u : 0u);
    listOn(s, pixel, face, cells, 24u * layer, first, last, true, taken,
           ~orderedDepth(lightDepth(d, face) + depthError));
    return;
  }
  CrossingFaces faces = crossingFaces(d, face, w, position.w, first, last);
  if (faces.count == 0u) {
    testsEveryTriangle(s, pixel);
    return;
  }
  uint extra = 0u;
  bool wide = false;  // kCountWork
  for (uint i = 0u; i < faces.count; ++i) {
    uvec2 span = faces.last[i] - faces.first[i] + 1u;
    extra += span.x * span.y;
    wide = wide || any(greaterThan(span, uvec2(4u)));
  }
  uint taken;
  if (!takeNodes(s, pixel, extra - 1u, taken)) return;
  countWork(kFaceCrossingSum, 1u);
  countWork(kWideBoxSum, wide ? 1u : 0u);
  // In the faces' own layers. The heat map counts only the samples listed on their own face alone
  // (listed()); the traversal, after this pass, skips the faces without a bit here.
  for (uint i = 0u; i < faces.count; ++i) {
    uint f = faces.face[i];
    listOn(s, pixel, f, 0u, 0u, faces.first[i], faces.last[i], i == 0u, taken,
           ~orderedDepth(lightDepth(d, f) + depthError));
    if (kThreshold > 0u) atomicOr(projections[24], 1u << f);
  }
}
