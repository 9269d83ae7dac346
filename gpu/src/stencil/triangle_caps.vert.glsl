#version 460
#extension GL_GOOGLE_include_directive : require
// Caps straight from the triangles: light caps take 3 vertices per triangle (vertex i is corner
// i % 3 of triangle i / 3), dark caps 9 (corner i % 3 of piece i / 3 % 3 of triangle i / 9). A
// triangle with a non-zero facing gives its light cap (sorted welded corners, counter-clockwise
// seen from the light) or, with `dark`, the reversed cap at infinity: piece 0 alone, or where the
// light grazes the triangle's plane the fan of shadow_volume_math.glslh's darkCapIsGrazing(). A
// triangle with facing 0, and an unused piece, collapse to a point outside the view, which
// rasterizes nothing.
layout(set = 0, binding = 2, std430) readonly buffer Vertices { vec4 vertices[]; };  // welded, w = 1
layout(set = 0, binding = 3, std430) readonly buffer Planes { vec4 planes[]; };
layout(set = 0, binding = 4, std430) readonly buffer Sorted { uvec4 sorted[]; };  // P0 < P1 < P2

#include "stencil/silhouette_volume_constants.h"

#include "shadow_volume_math.glslh"

const vec4 kNowhere = vec4(2.0, 2.0, 0.0, 1.0);

void main() {
  bool dark = pc.mode != 0u;
  uint t = uint(gl_VertexIndex) / (dark ? 9u : 3u);
  uint piece = dark ? uint(gl_VertexIndex) / 3u % 3u : 0u;
  uint corner = uint(gl_VertexIndex) % 3u;
  int f = facing(planes[t], pc.light);
  if (f == 0) {
    gl_Position = kNowhere;
    return;
  }
  uvec4 s = sorted[t];
  if (!dark) {
    // Light cap P0, P1, P2 for f > 0 and P0, P2, P1 for f < 0.
    uint v = corner == 0u ? s.x : ((corner == 1u) != (f < 0) ? s.y : s.z);
    gl_Position = pc.viewProjection * vertices[v];
    return;
  }
  // The dark cap the other way round: P0, P2, P1 for f > 0.
  uvec3 c = f > 0 ? s.xzy : s.xyz;
  vec4 d[3] = vec4[3](extrude(vertices[c.x].xyz, pc.light), extrude(vertices[c.y].xyz, pc.light),
                      extrude(vertices[c.z].xyz, pc.light));
  if (!darkCapIsGrazing(planes[t], pc.light, d[0], d[1], d[2])) {
    gl_Position = piece == 0u ? pc.viewProjection * d[corner] : kNowhere;
    return;
  }
  gl_Position = pc.viewProjection * (corner == 0u ? darkCapApex(planes[t], f) : d[(piece + corner - 1u) % 3u]);
}
