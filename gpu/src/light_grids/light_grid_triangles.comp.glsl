#version 460
#extension GL_GOOGLE_include_directive : require
// One invocation per triangle writes its texels of the triangle image (light_grid_triangles.glslh)
// from the scene's buffers and this light's sides.
layout(local_size_x = 64) in;

#include "light_grid.glslh"
#define kTriangleImageBinding 3
#define kTriangleImageQualifier writeonly
#define kTriangleImageWriter
#include "light_grid_triangles.glslh"
#include "linear_invocation.glslh"

void main() {
  uint t = linearInvocation();
  if (t >= pc.triangleCount) return;
  imageStore(triangleImage, triangleTexel(t, 0u), uvec4(floatBitsToUint(corner(t, 0u)), uint(sides[t])));
  imageStore(triangleImage, triangleTexel(t, 1u), uvec4(floatBitsToUint(corner(t, 1u)), 0u));
  imageStore(triangleImage, triangleTexel(t, 2u), uvec4(floatBitsToUint(corner(t, 2u)), 0u));
}
