#version 460
#extension GL_GOOGLE_include_directive : require
// Deferred shading as a compute pass (glsl/shaded_pixel.glslh) in ShadingPass's work-group shape.
layout(local_size_x_id = 0, local_size_y_id = 1) in;

layout(set = 0, binding = 4, rgba8) uniform writeonly image2D shaded;

#include "shaded_pixel.glslh"

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(shaded)))) return;
  imageStore(shaded, p, shadedPixel(p));
}
