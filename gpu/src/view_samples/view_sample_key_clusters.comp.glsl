#version 460
#extension GL_GOOGLE_include_directive : require
// Per tile (one invocation each), its clusters: its samples grouped by depth slice
// (sombra/gpu/depth_slices.hpp), each cluster in a slot of its own with its Morton key, the bits of
// the tile's column, row and slice interleaved from the lowest up (a coordinate that runs out of
// bits leaves the others on), so that clusters near in screen and depth are near in key order;
// and its two boxes as view_sample_boxes.comp.glsl bounds a level-1 cell's samples: the union of
// their sampleBounds() (exact min / max), split at the middle of its longest side, so that every
// sample's box lies in a box of the cluster, bit for bit.
layout(local_size_x = 64) in;

#include "view_sample_key_build.glslh"
#include "sample_bounds.glslh"
#include "linear_invocation.glslh"

const vec3 kEmptyLo = vec3(3.4e38), kEmptyHi = vec3(-3.4e38);

// depthSlice() of the sample's view depth, as view_sample_clusters.comp.glsl computes it.
uint sliceOf(vec3 p) {
  float slice = floor(log(dot(p - pc.origin.xyz, pc.forward.xyz) / pc.origin.w) * pc.forward.w);
  if (!(slice > 0.0)) return 0u;
  return uint(min(slice, float(pc.sliceCount - 1u)));
}

uvec2 mortonKey(uvec3 c) {
  uvec2 key = uvec2(0u);
  uint bit = 0u;
  uvec3 bits = uvec3(pc.bitsX, pc.bitsY, pc.bitsSlice);
  uint longest = max(bits.x, max(bits.y, bits.z));
  for (uint i = 0u; i < longest; ++i)
    for (int axis = 0; axis < 3; ++axis) {
      if (i >= bits[axis]) continue;
      key[bit / 32u] |= ((c[axis] >> i) & 1u) << (bit % 32u);
      ++bit;
    }
  return key;
}

// Per pixel of this invocation's tile (row-major): the slice and the position of its sample; the
// pixels with a sample, m of them, in increasing slice order, so that each cluster is a run.
uint slices[64];
vec4 points[64];
uint order[64];

// The union of the boxes of the samples order[first .. end - 1]; with split, only those on one side
// (near: < middle) of `axis`.
void bound(uint first, uint end, bool split, int axis, float middle, bool near, out vec3 lo, out vec3 hi) {
  lo = kEmptyLo;
  hi = kEmptyHi;
  for (uint j = first; j < end; ++j) {
    vec4 p = points[order[j]];
    if (split && (p[axis] < middle) != near) continue;
    vec3 sampleLo, sampleHi;
    sampleBounds(p, sampleLo, sampleHi);
    lo = min(lo, sampleLo);
    hi = max(hi, sampleHi);
  }
}

void main() {
  HierarchyLevel samples = levels[0];
  uvec2 tile = levels[1].tile;
  uvec2 tiles = (samples.size + tile - 1u) / tile;
  uint i = linearInvocation();
  if (i >= tiles.x * tiles.y) return;
  uvec2 t = uvec2(i % tiles.x, i / tiles.x);
  uvec2 first = t * tile;
  uint n = tile.x * tile.y;
  uint m = 0u, count = 0u;
  for (uint c = 0u; c < n; ++c) {
    ivec2 pixel = ivec2(first + uvec2(c % tile.x, c / tile.x));
    if (any(greaterThanEqual(uvec2(pixel), samples.size)) || imageLoad(triangles, pixel).r == kNoHit) continue;
    points[c] = imageLoad(positions, pixel);
    uint s = sliceOf(points[c].xyz);
    slices[c] = s;
    // Insertion in slice order: a tile's samples mostly come in few slices.
    uint j = m++;
    for (; j > 0u && slices[order[j - 1u]] > s; --j) order[j] = order[j - 1u];
    order[j] = c;
  }
  if (m == 0u) return;
  for (uint j = 0u; j < m; ++j) count += j == 0u || slices[order[j]] != slices[order[j - 1u]] ? 1u : 0u;
  // Every cluster holds a sample: capacity (the samples) slots hold them all.
  uint base = atomicAdd(clusterCount, count);
  uint end = 0u;
  for (uint k = 0u; k < count; ++k) {
    uint slot = base + k;
    uint start = end;
    uint s = slices[order[start]];
    uvec2 members = uvec2(0u);
    for (; end < m && slices[order[end]] == s; ++end) {
      uint c = order[end];
      members[c / 32u] |= 1u << (c % 32u);
      imageStore(pixelSlots, ivec2(first + uvec2(c % tile.x, c / tile.x)), uvec4(slot));
    }
    imageStore(slotImage, slotTexel(slot, 0u), uvec4(first.x | (first.y << 16), 0u, members));
    vec3 lo, hi;
    bound(start, end, false, 0, 0.0, false, lo, hi);
    vec3 extent = hi - lo;
    int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
    float middle = 0.5 * (lo[axis] + hi[axis]);
    vec3 nearLo, nearHi, farLo, farHi;
    bound(start, end, true, axis, middle, true, nearLo, nearHi);
    bound(start, end, true, axis, middle, false, farLo, farHi);
    uvec4 texels[kTexelsPerCell] = cellTexels(nearLo, nearHi, farLo, farHi);
    for (uint j = 0u; j < kTexelsPerCell; ++j) imageStore(slotImage, slotTexel(slot, 1u + j), texels[j]);
    imageStore(sortImage, sortTexel(slot), uvec4(mortonKey(uvec3(t, s)), slot, 0u));
  }
}
