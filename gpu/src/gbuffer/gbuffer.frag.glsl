#version 460
// G-buffer samples with the visible triangle's plane computed by every fragment from the scene
// buffers.
#include "gbuffer_sample.glslh"
#include "gbuffer_triangle.glslh"

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out uint outTriangle;

void main() {
  uint triangle = uint(gl_PrimitiveID);
  TrianglePlane t = trianglePlane(triangle, view.origin.xyz);
  gbufferSample(gl_FragCoord.xy, t.n, t.numerator, t.unitNormal, t.a, t.shape, outPosition, outNormal);
  outTriangle = triangle;
}
