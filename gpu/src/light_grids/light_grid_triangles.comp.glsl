#version 460
#extension GL_GOOGLE_include_directive : require
// One invocation per triangle writes its texels of the triangle image (triangle_image.glslh) from
// the scene's buffers and this light's sides, side 0 where its closed part drops it.
layout(local_size_x = 64) in;

#include "light_grid.glslh"
#define kTriangleImageBinding 3
#define kTriangleImageWriter
#include "triangle_image.glslh"
#include "exact_orientation.glslh"
#define kClosedPartsBinding 4
#include "closed_part_rules.glslh"
#include "linear_invocation.glslh"

void main() {
  uint t = linearInvocation();
  if (t >= pc.triangleCount) return;
  vec3 c[3] = vec3[3](corner(t, 0u), corner(t, 1u), corner(t, 2u));
  storeTriangle(t, c, closedPartDrops(t, sides[t]) ? 0 : sides[t]);
}
