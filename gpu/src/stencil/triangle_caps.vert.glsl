#version 460
#extension GL_GOOGLE_include_directive : require
// Caps straight from the triangles: vertex i is corner i % 3 of triangle i / 3. A triangle with a
// non-zero facing gives its light cap (sorted welded corners, counter-clockwise seen from the
// light) or, with `dark`, the reversed cap at infinity; one with facing 0 collapses to a point
// outside the view, which rasterizes nothing.
layout(set = 0, binding = 2, std430) readonly buffer Vertices { vec4 vertices[]; };  // welded, w = 1
layout(set = 0, binding = 3, std430) readonly buffer Planes { vec4 planes[]; };
layout(set = 0, binding = 4, std430) readonly buffer Sorted { uvec4 sorted[]; };  // P0 < P1 < P2

layout(push_constant) uniform Parameters {
  mat4 viewProjection;
  vec4 light;
  uint dark;
} pc;

#include "shadow_volume_math.glslh"

void main() {
  uint t = uint(gl_VertexIndex) / 3u;
  uint corner = uint(gl_VertexIndex) % 3u;
  int f = facing(planes[t], pc.light);
  if (f == 0) {
    gl_Position = vec4(2.0, 2.0, 0.0, 1.0);
    return;
  }
  uvec4 s = sorted[t];
  // Light cap P0, P1, P2 for f > 0 and P0, P2, P1 for f < 0; the dark cap the other way round.
  bool swapped = (f < 0) != (pc.dark != 0u);
  uint v = corner == 0u ? s.x : ((corner == 1u) != swapped ? s.y : s.z);
  vec4 x = vertices[v];
  gl_Position = pc.viewProjection * (pc.dark != 0u ? extrude(x.xyz, pc.light) : x);
}
