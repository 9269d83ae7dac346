#version 460
#extension GL_GOOGLE_include_directive : require
// The 10 x 6 grid folded onto the sides and dark cap of the light cap c0 c1 c2 (' at infinity).
// Every grid cell's four corners get points of which at most three differ, a repeated one only on
// adjacent corners, so whichever diagonal splits the cell it gives the same single triangle or
// none. The ring between the outer edges and the inner grid, which the tessellator fans as it
// likes, gets at most two points per side (c0 c1, c1 c2, c2 c0, c0): it rasterizes nothing, and
// its outline is the light cap's, which the second pass closes. Columns j = 1..9 of the inner
// grid rows i = 1..5 (corners of the cells that give a triangle):
//   i = 5:  c0  c0  c0  c0  c0  c0  c2  c2  c2
//   i = 4:  c0  c0' c0' c0' c0' c2' c2' Y   c2
//   i = 3:  c0  c0' c0' c0' c0' c2' c2' Y   c2
//   i = 2:  c0  c0' c1' c1' c1' c1' c1' X   c1
//   i = 1:  c0  c0  c0  c1  c1  c1  c1  c1  c1
// with X = c1, Y = c2' if c1 < c2, else X = c1', Y = c2. The cells give the dark cap and, for
// each edge AB with A < B (welded), the side quad split along A B' into A B B' and A A' B', the
// split its other triangles make too, from bit-identical points.
// The grid's cells run (j, i), (j+1, i), (j+1, i+1), (j, i+1) against the light cap's order, so
// `ccw` winds every triangle outwards (Vulkan's domain origin is upper left).
//
// Those two triangles reach the rasterizer with vertex orders of the tessellator's, which differ
// between the two triangles of the edge (X and Y put the edge's ends on other cell corners), and
// interpolated depth follows the vertex order: with a light 1e-6 of the diagonal above the top of
// `box`, the side of the top's edge z = 1 from the top triangle landed in front of a top sample
// its twin from the wall z = 1 stayed behind, and the pair did not cancel. So each face carries
// its depth as a flat output (tssv_triangle_side_plane.glslh), and the fragment stage writes it:
// the faces' cells share no corner (columns 4 and 5 and rows 3 and 4 repeat each other to keep
// them apart), so whichever corner the rasterizer takes a flat value from is the face's own, and
// the two sides on an edge get the same depth, bit for bit, at every pixel.
layout(quads, equal_spacing, ccw) in;

#include "adjacency_pulling.glslh"
#include "tssv_triangle_side_plane.glslh"

layout(location = 0) patch in uvec3 corners;

// Depth at framebuffer position (x, y): plane.x * x + plane.y * y + plane.z (plane.w == 0).
layout(location = 0) flat out vec4 depthPlane;

const uint kInner[5][9] = uint[5][9](uint[9](0, 0, 0, 1, 1, 1, 1, 1, 1), uint[9](0, 3, 4, 4, 4, 4, 4, 1, 1),
                                     uint[9](0, 3, 3, 3, 3, 5, 5, 5, 2), uint[9](0, 3, 3, 3, 3, 5, 5, 5, 2),
                                     uint[9](0, 0, 0, 0, 0, 0, 2, 2, 2));

void main() {
  uint j = uint(round(gl_TessCoord.x * 10.0));
  uint i = uint(round(gl_TessCoord.y * 6.0));
  uint point;
  if (i == 0u || i == 6u || j == 0u || j == 10u) {
    point = j == 0u ? 0u : (i == 0u ? 1u : 2u);  // outer corners: c0, c0 | c1, c2
  } else {
    point = kInner[i - 1u][j - 1u];
    if (j == 8u && corners.y > corners.z && i >= 2u && i <= 4u) point = i == 2u ? 4u : 2u;
  }
  // point % 3 is the corner, point / 3 == 1 at infinity; toClip and extrude as the caps use them.
  vec4 x = vertices[corners[point % 3u]];
  gl_Position = toClip(point >= 3u ? extrude(x.xyz, pc.light) : x);
  // The face whose cells have this vertex as a corner: the sides c0 c1 (columns 2..4, rows 1..2),
  // c1 c2 (7..9, 2..3), c2 c0 (5..7, 4..5) and the dark cap at infinity (5..6, 2..3, depth 0).
  if (j >= 2u && j <= 4u && i >= 1u && i <= 2u)
    depthPlane = sidePlane(corners.x, corners.y);
  else if (j >= 7u && j <= 9u && i >= 2u && i <= 3u)
    depthPlane = sidePlane(corners.y, corners.z);
  else if (j >= 5u && j <= 7u && i >= 4u && i <= 5u)
    depthPlane = sidePlane(corners.z, corners.x);
  else
    depthPlane = vec4(0.0);
}
