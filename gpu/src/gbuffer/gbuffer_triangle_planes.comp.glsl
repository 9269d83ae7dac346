#version 460
#extension GL_GOOGLE_include_directive : require
// GBufferPlanes::Visibility's per-triangle records, computed once per scene content
// (GBufferPass::positionsMoved() again after a move): the view-independent part of
// trianglePlane(), with its arithmetic, so that gbuffer_resolve.comp.glsl gets the bits the other
// ways compute per vertex or per fragment. Record t is planes[3t .. 3t + 2]: (n, shape),
// (normalize(n), 0), (corner a, 0).
layout(local_size_x = 64) in;

#include "linear_invocation.glslh"
#include "gbuffer_triangle.glslh"

layout(set = 0, binding = 2, std430) writeonly buffer Planes { vec4 planes[]; };

layout(push_constant) uniform Count { uint triangleCount; };

void main() {
  uint triangle = linearInvocation();
  if (triangle >= triangleCount) return;
  TrianglePlane t = trianglePlane(triangle, vec3(0.0));
  planes[3 * triangle] = vec4(t.n, t.shape);
  planes[3 * triangle + 1] = vec4(t.unitNormal, 0.0);
  planes[3 * triangle + 2] = vec4(t.a, 0.0);
}
