#version 460
#extension GL_GOOGLE_include_directive : require
// One point per triangle: its light cap (pc.darkCaps == 0) or, for a point light, its reversed
// dark cap at infinity, when its facing is non-zero; the corners of triangle_caps.vert.glsl.
layout(points) in;
layout(triangle_strip, max_vertices = 3) out;

#include "adjacency_pulling.glslh"

void main() {
  uint t = gl_PrimitiveIDIn;
  int f = facing(planes[t], pc.light);
  if (f == 0) return;
  uvec3 c = capCorners(t, f);
  if (pc.darkCaps == 0u) {
    gl_Position = toClip(vertices[c.x]);
    EmitVertex();
    gl_Position = toClip(vertices[c.y]);
    EmitVertex();
    gl_Position = toClip(vertices[c.z]);
    EmitVertex();
  } else {
    gl_Position = toClip(extrude(vertices[c.x].xyz, pc.light));
    EmitVertex();
    gl_Position = toClip(extrude(vertices[c.z].xyz, pc.light));
    EmitVertex();
    gl_Position = toClip(extrude(vertices[c.y].xyz, pc.light));
    EmitVertex();
  }
}
