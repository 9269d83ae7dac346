#version 460
#extension GL_GOOGLE_include_directive : require
// Ch. 6.1, first method (Fig. 6.1): one patch per triangle, tessellated into its three sides and
// its dark cap; the light caps come in a second pass. Fig. 6.1 tessellates a triangle with inner
// level 3, whose ring quads the tessellator splits along a diagonal of its choosing, so two
// triangles sharing an edge could split their (opposite) side quads differently and fail to
// cancel. Here a quad patch with a 9 x 5 grid (outer levels 1) is used instead, laid out in
// tssv_triangle_two_pass.tese.glsl so that every emitted triangle is fixed whatever diagonals the
// tessellator picks. Triangles with facing 0 are discarded (outer level 0).
layout(vertices = 1) out;

#include "adjacency_pulling.glslh"

layout(location = 0) in uint triangle[];  // tssv_triangle_pulling.vert.glsl

// The light cap's welded corners c0 c1 c2, in its order: c0 = P0 is the smallest, c1 < c2 for
// facing > 0 (P0 P1 P2).
layout(location = 0) patch out uvec3 corners;

void main() {
  uint t = triangle[0];
  int f = facing(planes[t], pc.light);
  float level = f != 0 ? 1.0 : 0.0;
  gl_TessLevelOuter[0] = level;
  gl_TessLevelOuter[1] = level;
  gl_TessLevelOuter[2] = level;
  gl_TessLevelOuter[3] = level;
  gl_TessLevelInner[0] = 9.0 * level;
  gl_TessLevelInner[1] = 5.0 * level;
  if (f == 0) return;
  corners = capCorners(t, f);
}
