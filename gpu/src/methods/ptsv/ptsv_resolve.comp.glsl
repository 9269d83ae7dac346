#version 460
#extension GL_GOOGLE_include_directive : require
// The mask from the marks: a sample is shadowed when its own bit or that of any cell above it is
// set, else in doubt where its doubt bit is; the background is lit.
layout(local_size_x = 8, local_size_y = 8) in;

#include "ptsv_common.glslh"
#include "mask_values.glslh"

bool marked(uint level, uint cell) { return (marks[levels[level].markOffset + cell / 32u] & (1u << (cell % 32u))) != 0u; }

void main() {
  uvec2 pixel = gl_GlobalInvocationID.xy;
  uvec2 size = levels[0].size;
  if (any(greaterThanEqual(pixel, size))) return;
  bool shadowed = false, doubted = false;
  if (imageLoad(triangles, ivec2(pixel)).r != kNoHit) {
    uint index = pixel.y * size.x + pixel.x;
    shadowed = marked(0u, index);
    // The keyed hierarchy's node above a cluster is its place divided by the branching factor.
    uint node = kKeyedHierarchy ? places[imageLoad(pixelSlots, ivec2(pixel)).r] : 0u;
    for (uint level = 1u; level <= pc.topLevel && !shadowed; ++level) {
      uvec2 cell = pixel >> levels[level].footprintShift;
      shadowed = marked(level, kKeyedHierarchy ? node : cell.y * levels[level].size.x + cell.x);
      node /= pc.branching;
    }
    doubted = (marks[pc.doubtOffset + index / 32u] & (1u << (index % 32u))) != 0u;
  }
  imageStore(mask, ivec3(pixel, pc.maskLayer), vec4(shadowed ? kMaskShadow : (doubted ? kMaskDoubt : kMaskLit)));
}
