#version 460
#extension GL_GOOGLE_include_directive : require
// Fig. 6.1 b-d: the outline of the tessellated triangle keeps the corners, its inner triangle is
// moved onto them and pushed to infinity. The ring between them becomes the three sides, the
// inner triangle the dark cap, wound against the light cap that the second pass draws: domain
// corners (1,0,0), (0,1,0), (0,0,1) are the cap's corners 0, 2, 1 (`cw`: Vulkan's domain origin
// is upper left).
layout(triangles, fractional_odd_spacing, cw) in;

#include "adjacency_pulling.glslh"

layout(location = 0) patch in vec4 corners[3];

void main() {
  vec3 w = gl_TessCoord;
  uint corner = w.x >= w.y && w.x >= w.z ? 0u : (w.y >= w.z ? 2u : 1u);
  vec4 x = corners[corner];
  bool outline = max(w.x, max(w.y, w.z)) > 0.99;
  gl_Position = toClip(outline ? x : extrude(x.xyz, pc.light));
}
