#version 460
#extension GL_GOOGLE_include_directive : require
// The mask from the shadow and doubt bits (the every-triangle list's samples' too).
layout(local_size_x = 8, local_size_y = 8) in;

#include "ofts_common.glslh"

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(positions);
  if (any(greaterThanEqual(pixel, size))) return;
  uint verdict = kLit;
  if (imageLoad(triangles, pixel).r != kNoHit) {
    uint bit = 1u << (pixel.x & 31);
    verdict = (imageLoad(shadowed, bitTexel(pixel, 0)).r & bit) != 0u
                  ? kShadow
                  : ((imageLoad(shadowed, bitTexel(pixel, 1)).r & bit) != 0u ? kDoubt : kLit);
    countWork(kSamplesSum, 1u);
  }
  imageStore(mask, ivec3(pixel, pc.maskLayer),
             vec4(verdict == kShadow ? kMaskShadow : (verdict == kDoubt ? kMaskDoubt : kMaskLit)));
}
