#version 460
#extension GL_GOOGLE_include_directive : require
// GBufferPlanes::Visibility's resolve: for each pixel the visibility pass left a triangle in, the
// sample gbuffer.frag.glsl would have written there (the same arithmetic on the same pixel centre,
// so the same bits), computed once per pixel rather than once per rasterized fragment, from the
// triangle's record (gbuffer_triangle_planes.comp.glsl: one load of the plane instead of the
// corners' nine and their cross product); nothing on the background, which GBufferTargets leave
// undefined.
layout(local_size_x = 64) in;

#include "gbuffer_sample.glslh"

#include "sombra/image/no_hit.h"

layout(set = 0, binding = 0, std430) readonly buffer Planes { vec4 planes[]; };
layout(set = 0, binding = 1, r32ui) uniform readonly uimage2D triangles;
layout(set = 0, binding = 2, rgba32f) uniform writeonly image2D positions;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D normals;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(triangles)))) return;
  uint triangle = imageLoad(triangles, p).r;
  if (triangle == kNoHit) return;
  vec4 plane = planes[3 * triangle];
  vec3 unitNormal = planes[3 * triangle + 1].xyz;
  vec3 a = planes[3 * triangle + 2].xyz;
  // trianglePlane()'s numerator, the one part that depends on the view.
  float numerator = dot(plane.xyz, a - view.origin.xyz);
  vec4 position, normal;
  gbufferSample(vec2(p) + 0.5, plane.xyz, numerator, unitNormal, a, plane.w, position, normal);
  imageStore(positions, p, position);
  imageStore(normals, p, normal);
}
