#version 460
#extension GL_GOOGLE_include_directive : require
// The quads of the tessellated patch folded into the closed volume of the light cap c0 c1 c2
// (' at infinity): the outline's bottom corners become c0, its top corners c0', the inner ring
// (x, y in {1/3, 2/3}) c2 (1/3, 1/3), c1 (2/3, 1/3), c1' (2/3, 2/3), c2' (1/3, 2/3). Then the
// bottom strip collapses to the light cap c0 c1 c2, the top strip to the dark cap c0' c2' c1',
// the right strip, the inner quad and the left strip are the sides of c0c1, c1c2 and c2c0, and
// the outline's vertical edges c0 c0' are glued to each other. Domain cycles run as the quad
// (B, A, A', B') of the silhouette sides does; `cw` since Vulkan's domain origin is upper left.
layout(quads, fractional_odd_spacing, cw) in;

#include "adjacency_pulling.glslh"

layout(location = 0) patch in vec4 corners[3];
// 1 at infinity, 0 on the light cap: exactly 0 only on the light cap (tssv_triangle.frag.glsl).
layout(location = 0) noperspective out float atInfinity;

void main() {
  vec2 xy = gl_TessCoord.xy;
  bool outline = min(min(xy.x, xy.y), min(1.0 - xy.x, 1.0 - xy.y)) < 0.1;
  bool top = xy.y > 0.5;
  uint corner = outline ? 0u : (xy.x > 0.5 ? 1u : 2u);
  vec4 x = corners[corner];
  atInfinity = top ? 1.0 : 0.0;
  gl_Position = toClip(top ? extrude(x.xyz, pc.light) : x);
}
