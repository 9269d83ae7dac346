#version 460
#extension GL_GOOGLE_include_directive : require
// The 11 x 9 grid folded onto the whole closed volume of the light cap c0 c1 c2 (' at infinity).
// Its inner vertices (j, i), j = 1..10 left to right, i = 1..8 bottom to top, get the points
//   i = 8:  c0  c0  c0  c0  c0  c0  c0  c0  c0  c0
//   i = 7:  c0  c0' c0' c0' c0' c0' c0' c0' c0' c0
//   i = 6:  c0  c0' c1' c1' c1' c1' c1' c1' c0' c0
//   i = 5:  c0  c0' c0' c2' c2' c1' c1' c0' c0' c0
//   i = 4:  c0  c0' c0' c2' c2' c1' c1' c0' c0' c0
//   i = 3:  c0  c0  c0  c2  c2  c1  c1  c0  c0  c0
//   i = 2:  c0  c0  c0  c2  c2  c1  c1  c0  c0  c0
//   i = 1:  c0  c0  c0  c0  c0  c0  c0  c0  c0  c0
// and cells (j, i), (j+1, i), (j+1, i+1), (j, i+1) give five faces: the light cap c0 c1 c2 at
// (5, 1), the sides c0 c2 c2' c0', c2 c1 c1' c2' and c1 c0 c0' c1' at (3, 3), (5, 3), (7, 3), and
// the dark cap c0' c2' c1' at (3, 5), every side wound outwards as the cap edge it extrudes runs
// the other way. Every other cell has at most two distinct points and the ring between the outer
// edges and the grid only c0, so whatever diagonals and fans the tessellator picks, they
// rasterize nothing. The rows and columns that repeat one another keep the faces apart: no
// vertex is a corner of two faces, so each carries its own face's depth as a flat output.
//
// That depth is why there is a fragment stage: each side's is the depth of the plane through its
// welded edge and the light (tssv_triangle_side_plane.glslh), the same bits for both triangles of
// the edge, which the tessellator emits with vertex orders and diagonals of its own.
// The light cap lies on its own triangle, which the G-buffer holds unless something nearer hides
// it, so it is put behind everything (as the thesis does, Sec. 6.3) except
// where it lies in front of the near plane, which clipped it out of the G-buffer.
layout(quads, equal_spacing, cw) in;

#include "adjacency_pulling.glslh"
#include "tssv_triangle_side_plane.glslh"

layout(location = 0) patch in uvec3 corners;

// Depth at framebuffer position (x, y): plane.x * x + plane.y * y + plane.z when plane.w == 0;
// plane.w == 1 marks the light cap.
layout(location = 0) flat out vec4 depthPlane;

// point | face << 3 for vertex (j, i) at [i - 1][j - 1]: point % 3 is the corner, point >= 3 at
// infinity; face 0 the light cap, 1 the dark cap, 2 + k the side on cap edge corners k, k + 1.
const uint kGrid[8][10] = uint[8][10](uint[10](0, 0, 0, 0, 0, 0, 0, 0, 0, 0),
                                      uint[10](0, 0, 0, 2, 2, 1, 1, 0, 0, 0),
                                      uint[10](0, 0, 32, 34, 26, 25, 17, 16, 0, 0),
                                      uint[10](0, 3, 35, 37, 29, 28, 20, 19, 3, 0),
                                      uint[10](0, 3, 11, 13, 5, 4, 4, 3, 3, 0),
                                      uint[10](0, 3, 12, 12, 4, 4, 4, 4, 3, 0),
                                      uint[10](0, 3, 3, 3, 3, 3, 3, 3, 3, 0),
                                      uint[10](0, 0, 0, 0, 0, 0, 0, 0, 0, 0));

void main() {
  uint j = uint(round(gl_TessCoord.x * 11.0));
  uint i = uint(round(gl_TessCoord.y * 9.0));
  uint entry = i == 0u || i == 9u || j == 0u || j == 11u ? 0u : kGrid[i - 1u][j - 1u];
  uint point = entry & 7u;
  uint face = entry >> 3u;
  vec4 x = vertices[corners[point % 3u]];
  gl_Position = toClip(point >= 3u ? extrude(x.xyz, pc.light) : x);
  if (face == 0u)
    depthPlane = vec4(0.0, 0.0, 0.0, 1.0);
  else if (face == 1u)
    depthPlane = vec4(0.0);  // at infinity
  else
    depthPlane = sidePlane(corners[face - 2u], corners[(face - 1u) % 3u]);
}
