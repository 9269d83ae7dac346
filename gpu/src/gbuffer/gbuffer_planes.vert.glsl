#version 460
// G-buffer pass with the triangle's plane computed per vertex (MethodOptions::gbufferPlanes): a
// non-indexed draw of the whole soup, so that vertex 3t + k is corner k of scene triangle t (and
// gl_PrimitiveID is t), and every vertex of a triangle computes that triangle's plane, which
// reaches gbuffer_planes.frag.glsl flat whatever the provoking vertex: the fragments spend no
// loads on the triangle.
#include "gbuffer_view.glslh"

layout(set = 0, binding = 0, std430) readonly buffer Positions { float coordinates[]; };
layout(set = 0, binding = 1, std430) readonly buffer Triangles { uint indices[]; };

layout(location = 0) flat out vec4 plane;       // xyz: the unnormalized normal n; w: n . (corner 0 - eye)
layout(location = 1) flat out vec3 unitNormal;  // normalize(n)
layout(location = 2) flat out vec4 cornerShape;  // xyz: corner 0; w: |corner 1 - corner 0| |corner 2 - corner 0| / |n|

vec3 corner(uint triangle, uint k) {
  uint v = indices[3 * triangle + k];
  return vec3(coordinates[3 * v], coordinates[3 * v + 1], coordinates[3 * v + 2]);
}

void main() {
  uint triangle = uint(gl_VertexIndex) / 3;
  vec3 a = corner(triangle, 0);
  vec3 u = corner(triangle, 1) - a, v = corner(triangle, 2) - a;
  vec3 n = cross(u, v);
  plane = vec4(n, dot(n, a - view.origin.xyz));
  unitNormal = normalize(n);
  cornerShape = vec4(a, length(u) * length(v) / length(n));
  gl_Position = view.viewProjection * vec4(corner(triangle, uint(gl_VertexIndex) % 3), 1.0);
}
