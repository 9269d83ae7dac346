#version 460
#extension GL_GOOGLE_include_directive : require
// One level of the view-sample hierarchy: per cell, the bounds of its children's boxes (level 1:
// of its samples' positions, background left out). min/max are exact, so every sample lies in
// the box of each cell above it, bit for bit.
layout(local_size_x = 64) in;

#include "view_sample_hierarchy.glslh"

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D positions;
layout(set = 0, binding = 1, r32ui) uniform readonly uimage2D triangles;
layout(set = 0, binding = 2, std430) readonly buffer Levels { Level levels[]; };
layout(set = 0, binding = 3, std430) buffer Boxes { Box boxes[]; };

layout(push_constant) uniform Constants {
  uint level;  // >= 1
} pc;

#include "linear_invocation.glslh"

void main() {
  Level cells = levels[pc.level];
  uint i = linearInvocation();
  if (i >= cells.size.x * cells.size.y) return;
  Level children = levels[pc.level - 1];
  uvec2 cell = uvec2(i % cells.size.x, i / cells.size.x);
  vec3 lo = vec3(3.4e38), hi = vec3(-3.4e38);
  for (uint dy = 0; dy < cells.tile.y; ++dy)
    for (uint dx = 0; dx < cells.tile.x; ++dx) {
      uvec2 c = cell * cells.tile + uvec2(dx, dy);
      if (any(greaterThanEqual(c, children.size))) continue;
      if (pc.level == 1) {
        if (imageLoad(triangles, ivec2(c)).r == kNoHit) continue;
        vec3 p = imageLoad(positions, ivec2(c)).xyz;
        lo = min(lo, p);
        hi = max(hi, p);
      } else {
        Box b = boxes[children.boxOffset + c.y * children.size.x + c.x];
        lo = min(lo, b.lo.xyz);
        hi = max(hi, b.hi.xyz);
      }
    }
  boxes[cells.boxOffset + i] = Box(vec4(lo, 0.0), vec4(hi, 0.0));
}
