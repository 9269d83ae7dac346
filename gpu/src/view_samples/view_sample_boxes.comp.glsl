#version 460
#extension GL_GOOGLE_include_directive : require
// One level of the view-sample hierarchy: per cell, its children (samples at level 1, else the
// children's boxes) split at the middle of the longest side of their bounds into two boxes, so
// that a cell across a depth discontinuity does not bound the empty space between its surfaces.
// A sample counts as its box sampleBounds() (its exact position's); min/max are exact, so every
// sample's box lies in a box of each cell above it, bit for bit.
layout(local_size_x = 64) in;

#define kBoxImageBinding 3
#define kBoxImageWritten
#include "view_sample_hierarchy.glslh"

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D positions;
layout(set = 0, binding = 1, r32ui) uniform readonly uimage2D triangles;
layout(set = 0, binding = 2, std430) readonly buffer Levels { HierarchyLevel levels[]; };

#include "view_samples/view_sample_boxes_constants.h"

#include "sample_bounds.glslh"

#include "linear_invocation.glslh"

const vec3 kEmptyLo = vec3(3.4e38), kEmptyHi = vec3(-3.4e38);

// [lo, hi] grown by box b unless it is empty or, with split, its centre is not on the side `near`
// of `axis` (near: < middle).
void grow(HierarchyBox b, bool split, int axis, float middle, bool near, inout vec3 lo, inout vec3 hi) {
  if (b.lo.x > b.hi.x || (split && (0.5 * (b.lo[axis] + b.hi[axis]) < middle) != near)) return;
  lo = min(lo, b.lo.xyz);
  hi = max(hi, b.hi.xyz);
}

// The union of a cell's children: its samples at level 1 (background left out), else its
// children's boxes. With split, only those on one side (near: < middle) of `axis`, a box by its
// centre.
void bound(HierarchyLevel cells, HierarchyLevel children, uvec2 first, uvec2 end, bool split, int axis, float middle, bool near,
           out vec3 lo, out vec3 hi) {
  lo = kEmptyLo;
  hi = kEmptyHi;
  for (uint y = first.y; y < end.y; ++y)
    for (uint x = first.x; x < end.x; ++x) {
      if (pc.level == 1) {
        if (imageLoad(triangles, ivec2(x, y)).r == kNoHit) continue;
        vec4 p = imageLoad(positions, ivec2(x, y));
        if (split && (p[axis] < middle) != near) continue;
        vec3 sampleLo, sampleHi;
        sampleBounds(p, sampleLo, sampleHi);
        lo = min(lo, sampleLo);
        hi = max(hi, sampleHi);
        continue;
      }
      HierarchyBox nearBox, farBox;
      loadCell(children.boxOffset + kBoxesPerCell * (y * children.size.x + x), nearBox, farBox);
      grow(nearBox, split, axis, middle, near, lo, hi);
      grow(farBox, split, axis, middle, near, lo, hi);
    }
}

void main() {
  HierarchyLevel cells = levels[pc.level];
  uint i = linearInvocation();
  if (i >= cells.size.x * cells.size.y) return;
  HierarchyLevel children = levels[pc.level - 1];
  uvec2 cell = uvec2(i % cells.size.x, i / cells.size.x);
  uvec2 first = cell * cells.tile;
  uvec2 end = min(first + cells.tile, children.size);
  vec3 lo, hi;
  bound(cells, children, first, end, false, 0, 0.0, false, lo, hi);
  vec3 extent = hi - lo;
  int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
  float middle = 0.5 * (lo[axis] + hi[axis]);
  vec3 nearLo, nearHi, farLo, farHi;
  bound(cells, children, first, end, true, axis, middle, true, nearLo, nearHi);
  bound(cells, children, first, end, true, axis, middle, false, farLo, farHi);
  storeCell(cells.boxOffset + kBoxesPerCell * i, nearLo, nearHi, farLo, farHi);
}
