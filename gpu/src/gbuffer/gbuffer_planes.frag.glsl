#version 460
// G-buffer samples with the visible triangle's plane from gbuffer_planes.vert.glsl (flat).
#include "gbuffer_sample.glslh"

layout(location = 0) flat in vec4 plane;
layout(location = 1) flat in vec3 unitNormal;
layout(location = 2) flat in vec4 cornerShape;

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out uint outTriangle;

void main() {
  gbufferSample(gl_FragCoord.xy, plane.xyz, plane.w, unitNormal, cornerShape.xyz, cornerShape.w, outPosition,
                outNormal);
  outTriangle = uint(gl_PrimitiveID);
}
