#version 460
#extension GL_GOOGLE_include_directive : require
// GBufferPlanes::Visibility's resolve: for each pixel the visibility pass left a triangle in, the
// sample gbuffer.frag.glsl would have written there (the same arithmetic on the same pixel centre,
// so the same bits), computed once per pixel rather than once per rasterized fragment; zero on
// the background, as the raster pass' clear.
layout(local_size_x = 64) in;

#include "gbuffer_sample.glslh"
#include "gbuffer_triangle.glslh"

#include "sombra/image/no_hit.h"

layout(set = 0, binding = 2, r32ui) uniform readonly uimage2D triangles;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D positions;
layout(set = 0, binding = 4, rgba32f) uniform writeonly image2D normals;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(triangles)))) return;
  uint triangle = imageLoad(triangles, p).r;
  vec4 position = vec4(0.0), normal = vec4(0.0);
  if (triangle != kNoHit) {
    TrianglePlane t = trianglePlane(triangle, view.origin.xyz);
    gbufferSample(vec2(p) + 0.5, t.n, t.numerator, t.unitNormal, t.a, t.shape, position, normal);
  }
  imageStore(positions, p, position);
  imageStore(normals, p, normal);
}
