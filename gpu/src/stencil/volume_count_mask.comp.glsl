#version 460
#extension GL_GOOGLE_include_directive : require
// The float counter's mask: a surface sample is lit where no volume holds it (count 0); the
// background stays lit. Under z-pass the camera's own count (camera_count.comp.glsl's crossings,
// whole: the stencil's increments add it modulo 256) is added here.
layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0, r32f) uniform readonly image2D counts;
layout(set = 0, binding = 1, r32ui) uniform readonly uimage2D triangles;
layout(set = 0, binding = 2, r8) uniform writeonly image2DArray mask;
layout(set = 0, binding = 3, std430) readonly buffer CameraCount { uint cameraCount[]; };

#include "stencil/volume_count_mask_constants.h"

#include "sombra/image/no_hit.h"

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(counts)))) return;
  // The faces' sum is exact up to 2^24 (the pass refuses deeper overlaps), and so is the camera's
  // count, at most the same overlap bound.
  float count = imageLoad(counts, pixel).r + (pc.addCameraCount != 0u ? float(cameraCount[0]) : 0.0);
  bool shadowed = imageLoad(triangles, pixel).r != kNoHit && count != 0.0;
  imageStore(mask, ivec3(pixel, pc.maskLayer), vec4(shadowed ? 0.0 : 1.0));
}
