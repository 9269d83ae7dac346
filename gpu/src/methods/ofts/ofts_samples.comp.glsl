#version 460
#extension GL_GOOGLE_include_directive : require
// The irregular z-buffer: each G-buffer sample joins the list of its light-space texel (in its
// face's first reprojected layer it falls in), or of every texel its error box meets, on its face
// and, where the box reaches past the face, on the neighbours across the edges it reaches
// (listedFaces()), the nodes beyond its first from the pool (all or none: a sample they do not fit
// joins the every-triangle list, as does one outside the lists' reach); it widens those faces'
// windows of texels with samples (the tight fit the traversal is restricted to) and raises its
// texels' farthest depth on each face (an upper bound of its exact position's).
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
  SampleFaces faces = listedFaces(d, faceOf(d), position.w);
  if (faces.count == 0u) {
    testsEveryTriangle(s, pixel);
    return;
  }
  uint face = faces.face[0], cells = 0u, layer = 0u;
  if (kThreshold > 0u && faces.count == 1u) {
    vec3 w = faceCoordinates(d, face);
    vec2 uv = w.xy / w.z;
    for (uint r = 0u; r < kRectangles; ++r) {
      GridLayer g = reprojectedLayer(face, r);
      if (inLayer(g, uv, w, position.w)) {
        faces.first[0] = layerTexelOf(g, uv);
        faces.last[0] = faces.first[0];
        cells = g.cells;
        layer = 1u + r;
        break;
      }
    }
  }
  uint extra = 0u, taken = 0u;
  bool wide = false;  // kCountWork
  for (uint i = 0u; i < faces.count; ++i) {
    uvec2 span = faces.last[i] - faces.first[i] + 1u;
    extra += span.x * span.y;
    wide = wide || any(greaterThan(span, uvec2(4u)));
  }
  --extra;
  if (extra > kMostNodes) {
    testsEveryTriangle(s, pixel);
    return;
  }
  if (extra > 0u) {
    taken = atomicAdd(poolTaken, extra);
    if (taken + extra > pc.capacity) {
      testsEveryTriangle(s, pixel);
      countWork(kPoolFullSum, 1u);
      return;
    }
    countWork(kPoolNodesSum, extra);
  }
  countWork(kFaceCrossingSum, faces.count > 1u ? 1u : 0u);
  countWork(kWideBoxSum, wide ? 1u : 0u);
  // The exact sample's depth is within its error of the float point's (sqrt 3 of it along a
  // direction).
  float depthError = pc.faceCount == 1u ? 1.74 * position.w : position.w;
  uint l = 24u * layer;
  for (uint i = 0u; i < faces.count; ++i) {
    face = faces.face[i];
    uvec2 first = faces.first[i], last = faces.last[i];
    uint farthest = ~orderedDepth(lightDepth(d, face) + depthError);
    for (uint y = first.y; y <= last.y; ++y)
      for (uint x = first.x; x <= last.x; ++x) {
        uint cell = cells + cellIndex(face, uvec2(x, y));
        if (i == 0u && x == first.x && y == first.y) {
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
    // The heat map counts only the samples listed on their own face alone (listed()); the
    // traversal, after this pass, skips the faces without a bit here.
    if (kThreshold > 0u && faces.count > 1u) atomicOr(projections[24], 1u << face);
  }
}
