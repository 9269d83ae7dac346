#version 460
// G-buffer samples with the visible triangle's plane computed by every fragment from the scene
// buffers.
#include "gbuffer_sample.glslh"

layout(set = 0, binding = 0, std430) readonly buffer Positions { float coordinates[]; };
layout(set = 0, binding = 1, std430) readonly buffer Triangles { uint indices[]; };

vec3 corner(uint triangle, uint k) {
  uint v = indices[3 * triangle + k];
  return vec3(coordinates[3 * v], coordinates[3 * v + 1], coordinates[3 * v + 2]);
}

void main() {
  uint triangle = uint(gl_PrimitiveID);
  vec3 a = corner(triangle, 0);
  vec3 u = corner(triangle, 1) - a, v = corner(triangle, 2) - a;
  vec3 n = cross(u, v);
  writeSample(triangle, n, dot(n, a - view.origin.xyz), normalize(n), a, length(u) * length(v) / length(n));
}
