#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
// Per triangle, its shadow frustum, a lower bound of its depth from the light, its key in the
// insertion order and an empty place in the tree; triangles whose plane holds the light exactly
// (lightSide() 0) and degenerate ones are absent, and so are those the closed parts' rules drop
// (the triangle's exact side opposite to the one its part keeps; an unknown side keeps it); the
// others are kPending, and those of the build's first phase (keys below pc.keys.y) are listed for
// its round 0 (dpsv_phase.comp.glsl lists the others later).
// One more invocation empties the root.
layout(local_size_x = 64) in;

#include "dpsv_common.glslh"
#include "linear_invocation.glslh"
#include "dpsv_rounds.glslh"

#define kClosedPartsBinding 12
#include "closed_part_rules.glslh"

// The distance from q to segment [a, b].
float segmentDistance(vec3 q, vec3 a, vec3 b) {
  vec3 ab = b - a;
  float t = dot(ab, ab) > 0.0 ? clamp(dot(q - a, ab) / dot(ab, ab), 0.0, 1.0) : 0.0;
  return length(q - (a + t * ab));
}

// lightDepth() of the triangle's nearest point, less its rounding: for a point light the distance
// from the light's scaled xyz to the triangle scaled by its w (lightDepth()'s units).
float triangleDepth(vec3 a, vec3 b, vec3 c) {
  if (pc.light.w == 0.0) return min(lightDepth(a), min(lightDepth(b), lightDepth(c))) - pc.depthMargin;
  vec3 l = pc.light.xyz;
  a *= pc.light.w;
  b *= pc.light.w;
  c *= pc.light.w;
  vec3 n = cross(b - a, c - a);
  float d = min(segmentDistance(l, a, b), min(segmentDistance(l, b, c), segmentDistance(l, c, a)));
  if (dot(n, n) > 0.0) {
    // The light's projection inside the triangle: the plane's distance is the nearest.
    vec3 q = l - n * (dot(n, l - a) / dot(n, n));
    bool inside = dot(cross(b - a, q - a), n) >= 0.0 && dot(cross(c - b, q - b), n) >= 0.0 &&
                  dot(cross(a - c, q - c), n) >= 0.0;
    if (inside) d = abs(dot(n, l - a)) / length(n);
  }
  return d - pc.depthMargin;
}

void main() {
  uint t = linearInvocation();
  if (t > pc.triangleCount) return;
  for (uint s = 0u; s < 7u; ++s) {
    tree[t].slots[s] = kEmpty;
    build[t].candidates[s] = kEmpty;
  }
  tree[t].subtreeDepth = uvec4(floatBitsToUint(1.0 / 0.0));
  tree[t].parent = kEmpty;
  for (uint k = 0u; k < kCrossingsPerTriangle; ++k) crossings[kCrossingsPerTriangle * t + k] = 0u;
  build[t].cursor = rootSlot();
  int side = t == pc.triangleCount ? 0 : lightSide(t);
  if (side == 0 || closedPartDrops(t, side)) {
    build[t].state = kAbsent;
    return;
  }
  bool rewound;
  Frustum f = shadowFrustum(t, side, rewound);
  tree[t].planes = f.planes;
  tree[t].outer = f.outer;
  build[t].rewound = side == kOrientationUnknown ? 2u : (rewound ? 1u : 0u);
  float depth = max(triangleDepth(corner(t, 0), corner(t, 1), corner(t, 2)), 0.0);
  build[t].depth = depth;
  build[t].order = orderKey(t);
  build[t].state = kPending;
  if (build[t].order < pc.keys.y) listPending(t, 0u);
}
