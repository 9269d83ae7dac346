#version 460
// G-buffer pass with the triangle's plane computed per vertex (MethodOptions::gbufferPlanes): a
// non-indexed draw of the whole soup, so that vertex 3t + k is corner k of scene triangle t (and
// gl_PrimitiveID is t), and every vertex of a triangle computes that triangle's plane, which
// reaches gbuffer_planes.frag.glsl flat whatever the provoking vertex: the fragments spend no
// loads on the triangle.
#include "gbuffer_view.glslh"
#include "gbuffer_triangle.glslh"

layout(location = 0) flat out vec4 plane;       // xyz: the unnormalized normal n; w: n . (corner 0 - eye)
layout(location = 1) flat out vec3 unitNormal;  // normalize(n)
layout(location = 2) flat out vec4 cornerShape;  // xyz: corner 0; w: |corner 1 - corner 0| |corner 2 - corner 0| / |n|

void main() {
  uint triangle = uint(gl_VertexIndex) / 3;
  TrianglePlane t = trianglePlane(triangle, view.origin.xyz);
  plane = vec4(t.n, t.numerator);
  unitNormal = t.unitNormal;
  cornerShape = vec4(t.a, t.shape);
  gl_Position = view.viewProjection * vec4(corner(triangle, uint(gl_VertexIndex) % 3), 1.0);
}
