#version 460
#extension GL_GOOGLE_include_directive : require
// ofts' rasterization path: a fragment is a texel of a face that a triangle's primitive drew
// (ofts_raster.geom.glsl); within the triangle's texel range and not separated from it by an edge
// half-plane (the compute traversal's tests, on the same values) it tests the texel's samples.

#include "ofts_common.glslh"
#include "light_grid_coverage_bounds.glslh"

layout(location = 0) flat in uvec4 cover;
layout(location = 1) flat in uvec4 range;
layout(location = 2) flat in vec4 edges[3];

void main() {
  uvec2 texel = uvec2(gl_FragCoord.xy);
  if (any(lessThan(texel, range.xy)) || any(greaterThan(texel, range.zw))) return;
  vec3 n[3] = vec3[3](edges[0].xyz, edges[1].xyz, edges[2].xyz);
  float reach[3] = float[3](edges[0].w, edges[1].w, edges[2].w);
  if (texelSeparated(n, reach, cover.z != 0u, faceLayer(uvec4(0u)), texel)) return;
  loadListTriangle(cover.x);
  testTexelSamples(cover.x, cellIndex(cover.y, texel), uintBitsToFloat(cover.w));
}
