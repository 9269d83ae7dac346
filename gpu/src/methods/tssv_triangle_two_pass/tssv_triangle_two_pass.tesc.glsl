#version 460
#extension GL_GOOGLE_include_directive : require
// Ch. 6.1, first method (Fig. 6.1): one patch per triangle. A triangle with non-zero facing is
// tessellated with outer levels (1, 1, 1) and inner level 3 into its outline and one inner
// triangle; the others are discarded (outer level 0).
layout(vertices = 1) out;

#include "adjacency_pulling.glslh"

layout(location = 0) patch out vec4 corners[3];  // the light cap's corners, in its order

void main() {
  uint t = gl_PrimitiveID;
  int f = facing(planes[t], pc.light);
  float level = f != 0 ? 1.0 : 0.0;
  gl_TessLevelOuter[0] = level;
  gl_TessLevelOuter[1] = level;
  gl_TessLevelOuter[2] = level;
  gl_TessLevelInner[0] = 3.0 * level;
  if (f == 0) return;
  uvec3 c = capCorners(t, f);
  corners[0] = vertices[c.x];
  corners[1] = vertices[c.y];
  corners[2] = vertices[c.z];
}
