#version 460
#extension GL_GOOGLE_include_directive : require
// Z-pass needs the stencil count of the camera itself (Heidmann's method silently assumes 0): the
// number of per-triangle volumes holding it, i.e. of triangles with a non-zero facing that the
// segment from the camera to the light crosses (to infinity for a directional light). One
// invocation per triangle; then one `finish` invocation turns the count into the instance count of
// the indirect draw that increments the stencil, modulo 256 as the stencil wraps.
layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Sorted { uvec4 sorted[]; };
layout(set = 0, binding = 1, std430) readonly buffer Planes { vec4 planes[]; };
layout(set = 0, binding = 2, std430) readonly buffer Vertices { vec4 vertices[]; };
// [0]: crossings, [4..7]: VkDrawIndirectCommand of the increments (vertices 3, first 0, 0).
layout(set = 0, binding = 3, std430) buffer Count { uint count[]; };

layout(push_constant) uniform Parameters {
  vec4 light;
  vec4 camera;  // w = 1
  uint triangles;
  uint finish;
} pc;

#include "linear_invocation.glslh"
#include "shadow_volume_math.glslh"

// Möller-Trumbore against the segment camera + t * d, 0 < t < tMax.
bool crosses(vec3 a, vec3 b, vec3 c, vec3 origin, vec3 d, float tMax) {
  vec3 e1 = b - a, e2 = c - a;
  vec3 p = cross(d, e2);
  float det = dot(e1, p);
  if (det == 0.0) return false;
  float inv = 1.0 / det;
  vec3 s = origin - a;
  float u = dot(s, p) * inv;
  if (u < 0.0 || u > 1.0) return false;
  vec3 q = cross(s, e1);
  float v = dot(d, q) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  float t = dot(e2, q) * inv;
  return t > 0.0 && t < tMax;
}

void main() {
  if (pc.finish != 0u) {
    count[5] = count[0] & 255u;
    return;
  }
  uint t = linearInvocation();
  if (t < pc.triangles && facing(planes[t], pc.light) != 0) {
    uvec4 s = sorted[t];
    bool point = pc.light.w != 0.0;
    vec3 d = point ? pc.light.xyz / pc.light.w - pc.camera.xyz : pc.light.xyz;
    if (crosses(vertices[s.x].xyz, vertices[s.y].xyz, vertices[s.z].xyz, pc.camera.xyz, d, point ? 1.0 : 3.0e38))
      atomicAdd(count[0], 1u);
  }
}
