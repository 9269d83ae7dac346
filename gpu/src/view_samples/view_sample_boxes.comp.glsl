#version 460
#extension GL_GOOGLE_include_directive : require
// One level of the view-sample hierarchy. Level 1: per cell, its samples (background left out)
// split at the middle of the longest side of their bounds into two boxes, so that a cell across a
// depth discontinuity does not bound the empty space between its surfaces. Above: per cell, the
// bounds of its children's boxes. min/max are exact, so every sample lies in one box of its
// level-1 cell and in the box of each cell above, bit for bit.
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

const vec3 kEmptyLo = vec3(3.4e38), kEmptyHi = vec3(-3.4e38);

void main() {
  Level cells = levels[pc.level];
  uint i = linearInvocation();
  if (i >= cells.size.x * cells.size.y) return;
  Level children = levels[pc.level - 1];
  uvec2 cell = uvec2(i % cells.size.x, i / cells.size.x);
  uvec2 first = cell * cells.tile;
  uvec2 end = min(first + cells.tile, children.size);
  vec3 lo = kEmptyLo, hi = kEmptyHi;
  if (pc.level > 1) {
    for (uint y = first.y; y < end.y; ++y)
      for (uint x = first.x; x < end.x; ++x) {
        uint child = y * children.size.x + x;
        for (uint k = 0; k < boxesPerCell(pc.level - 1); ++k) {
          Box b = boxes[children.boxOffset + boxesPerCell(pc.level - 1) * child + k];
          lo = min(lo, b.lo.xyz);
          hi = max(hi, b.hi.xyz);
        }
      }
    boxes[cells.boxOffset + i] = Box(vec4(lo, 0.0), vec4(hi, 0.0));
    return;
  }
  for (uint y = first.y; y < end.y; ++y)
    for (uint x = first.x; x < end.x; ++x) {
      if (imageLoad(triangles, ivec2(x, y)).r == kNoHit) continue;
      vec3 p = imageLoad(positions, ivec2(x, y)).xyz;
      lo = min(lo, p);
      hi = max(hi, p);
    }
  vec3 extent = hi - lo;
  int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
  float middle = 0.5 * (lo[axis] + hi[axis]);
  vec3 nearLo = kEmptyLo, nearHi = kEmptyHi, farLo = kEmptyLo, farHi = kEmptyHi;
  for (uint y = first.y; y < end.y; ++y)
    for (uint x = first.x; x < end.x; ++x) {
      if (imageLoad(triangles, ivec2(x, y)).r == kNoHit) continue;
      vec3 p = imageLoad(positions, ivec2(x, y)).xyz;
      if (p[axis] < middle) {
        nearLo = min(nearLo, p);
        nearHi = max(nearHi, p);
      } else {
        farLo = min(farLo, p);
        farHi = max(farHi, p);
      }
    }
  boxes[cells.boxOffset + 2 * i] = Box(vec4(nearLo, 0.0), vec4(nearHi, 0.0));
  boxes[cells.boxOffset + 2 * i + 1] = Box(vec4(farLo, 0.0), vec4(farHi, 0.0));
}
