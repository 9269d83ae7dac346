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
// That depth is why there is a fragment stage. Two triangles sharing an edge put opposite side
// quads on it that must cancel in the stencil; the tessellator emits them with vertex orders and
// diagonals of its own, and interpolated depth follows the vertex order, so where a side grazes
// a surface the two could land on different sides of it. Each side's depth is instead the depth
// of the plane through its welded edge A < B and the light, computed from the same bits for both.
// The light cap lies on its own triangle, which the G-buffer holds unless something nearer hides
// it, so it is put behind everything (as the thesis does, Sec. 6.3) except
// where it lies in front of the near plane, which clipped it out of the G-buffer.
layout(quads, equal_spacing, cw) in;

#include "adjacency_pulling.glslh"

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

// The plane through the welded vertices a, b and the light. view.hpp's projection has clip
// z = near * w, so the clip points p + s * e1 + t * e2 of the plane (e1, e2 at w = 0) are those
// with n . (x, y, w) = n . p.xyw for n = e1.xyw x e2.xyw, and the pixel at normalized (x, y) sees
// it at depth near / w = p.z * n . (x, y, 1) / n . p.xyw.
// e1 is the edge, e2 the extrusion of its end x nearer the light: |e1 x e2| is |e1| times the
// light's distance from the edge's line whichever end, and the rounding of each factor enters
// relative to |e1| |e2|, so the nearer end's shorter e2 makes the product the better conditioned
// (at the other end of an edge whose end the light is just above, e2 is nearly parallel to the
// edge and n lost most of its bits: a side of a ground triangle, a light 1e-6 above its corner,
// tilted in front of its own samples). The choice depends on the welded edge and the light only,
// so the two triangles of an edge still compute the same plane from the same bits.
vec4 sidePlane(uint a, uint b) {
  vec4 x = vertices[min(a, b)];
  vec4 y = vertices[max(a, b)];
  vec4 ex = extrude(x.xyz, pc.light);
  vec4 ey = extrude(y.xyz, pc.light);
  if (dot(ey.xyz, ey.xyz) < dot(ex.xyz, ex.xyz)) {
    vec4 t = x;
    x = y;
    y = t;
    ex = ey;
  }
  vec4 p = toClip(x);
  vec3 n = cross((pc.viewProjection * vec4(y.xyz - x.xyz, 0.0)).xyw, toClip(ex).xyw);
  float k = p.z / dot(n, p.xyw);
  return vec4(2.0 * k * n.x / pc.framebufferWidth, 2.0 * k * n.y / pc.framebufferHeight, k * (n.z - n.x - n.y), 0.0);
}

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
