#version 460
#extension GL_GOOGLE_include_directive : require
// Per level-1 cell of the view-sample hierarchy (one invocation each), its depth clusters: its
// samples grouped by depth slice (sombra/gpu/depth_slices.hpp), in increasing slice order, each
// with the union of its samples' sampleBounds() (exact min / max) and its members. Dense: a cell's clusters in its own B slots; pooled (the
// memory reduction): packed into one pool, a cell whose clusters do not fit getting none.
layout(local_size_x = 64) in;

#include "view_samples/view_sample_cluster_layout.h"
#include "view_sample_hierarchy.glslh"

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D positions;
layout(set = 0, binding = 1, r32ui) uniform readonly uimage2D triangles;
layout(set = 0, binding = 2, std430) readonly buffer Levels { HierarchyLevel levels[]; };
layout(set = 0, binding = 3, std430) writeonly buffer CellClusters { uvec2 cellClusters[]; };
layout(set = 0, binding = 4, std430) writeonly buffer Clusters { Cluster clusters[]; };
layout(set = 0, binding = 5, std430) buffer Pool { uint used; };

#include "view_samples/view_sample_clusters_constants.h"

#include "sample_bounds.glslh"

#include "linear_invocation.glslh"

const uint kNone = 0xffffffffu;

// depthSlice() of the sample's view depth (sliceCount - 1 <= kMaxDepthSlices is exact as a float).
uint sliceOf(vec3 p) {
  float slice = floor(log(dot(p - pc.origin.xyz, pc.forward.xyz) / pc.origin.w) * pc.forward.w);
  if (!(slice > 0.0)) return 0u;
  return uint(min(slice, float(pc.sliceCount - 1u)));
}

// Per child of this invocation's cell (row-major in its tile): the slice of its sample, kNone
// where it has none.
uint slices[64];

// The least of the n slices that is >= lower, kNone if none is.
uint nextSlice(uint n, uint lower) {
  uint m = kNone;
  for (uint c = 0u; c < n; ++c)
    if (slices[c] >= lower && slices[c] < m) m = slices[c];
  return m;
}

void main() {
  HierarchyLevel cells = levels[1];
  HierarchyLevel samples = levels[0];
  uint i = linearInvocation();
  if (i >= cells.size.x * cells.size.y) return;
  uvec2 first = uvec2(i % cells.size.x, i / cells.size.x) * cells.tile;
  uint n = cells.tile.x * cells.tile.y;
  for (uint c = 0u; c < n; ++c) {
    ivec2 pixel = ivec2(first + uvec2(c % cells.tile.x, c / cells.tile.x));
    bool hit = all(lessThan(uvec2(pixel), samples.size)) && imageLoad(triangles, pixel).r != kNoHit;
    slices[c] = hit ? sliceOf(imageLoad(positions, pixel).xyz) : kNone;
  }
  uint count = 0u;
  for (uint s = nextSlice(n, 0u); s != kNone; s = nextSlice(n, s + 1u)) ++count;
  uint base = i * pc.slotsPerCell;
  if (pc.slotsPerCell == 0u && count > 0u) {
    base = atomicAdd(used, count);
    if (base + count > pc.capacity) count = 0u;
  }
  cellClusters[i] = uvec2(base, count);
  // A lone cluster is never read: cptsv decides the samples of a cell with one one by one
  // (decideLevel1Cell(), ptsv_common.glslh).
  if (count <= 1u) return;
  uint k = 0u;
  for (uint s = nextSlice(n, 0u); k < count; s = nextSlice(n, s + 1u), ++k) {
    vec3 lo = vec3(3.4e38), hi = vec3(-3.4e38);
    uvec2 members = uvec2(0u);
    for (uint c = 0u; c < n; ++c) {
      if (slices[c] != s) continue;
      vec3 sampleLo, sampleHi;
      sampleBounds(imageLoad(positions, ivec2(first + uvec2(c % cells.tile.x, c / cells.tile.x))), sampleLo,
                   sampleHi);
      lo = min(lo, sampleLo);
      hi = max(hi, sampleHi);
      members[c / 32u] |= 1u << (c % 32u);
    }
    clusters[base + k] = Cluster(vec4(lo, 0.0), vec4(hi, 0.0), members);
  }
}
