#version 460
#extension GL_GOOGLE_include_directive : require
// Alg. 11: the 2|m| - 1 columns of the tessellated quad are bent onto the side quad. Column k
// (x = k / (2|m| - 1)) is (A, B), (C, D), (D, C), (B, A), (A, B), ... for k mod 4 = 0, 1, 2, 3:
// even cells become |m| copies of the quad A C D B, each turned by half a turn against the last
// (so equally wound), odd cells collapse, as do the rows the tessellator adds at y = 1/3, 2/3.
// (Alg. 11 writes round(x * m); the column index needs x times the factor.) Fractional odd spacing
// keeps every coordinate on that grid; `cw` since Vulkan's domain origin is upper left.
layout(quads, fractional_odd_spacing, cw) in;

#include "adjacency_pulling.glslh"
#include "side_clip.glslh"

layout(location = 0) patch in vec4 corners[4];

void main() {
  uint a = uint(round(gl_TessCoord.x * gl_TessLevelInner[0]));
  uint b = uint(round(gl_TessCoord.y));
  uint id = 2u * a + b;
  uint t = (id % 2u) ^ ((id / 4u) % 2u);
  uint l = ((id + 2u) / 4u) % 2u;
  vec4 x = corners[t + 2u * l];
  gl_Position = toClip(x);
  clipToScene(x, pc.clip.low, pc.clip.high);
}
