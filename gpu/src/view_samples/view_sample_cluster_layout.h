// The depth clusters under the level-1 cells of the view-sample hierarchy
// (view_samples/view_sample_clusters.hpp) as their buffers hold them, in the common subset of C++
// and GLSL (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_VIEW_SAMPLES_VIEW_SAMPLE_CLUSTER_LAYOUT_H
#define SOMBRA_GPU_VIEW_SAMPLES_VIEW_SAMPLE_CLUSTER_LAYOUT_H

#include "sombra/util/glsl_subset.h"

SOMBRA_GLSL_BEGIN

// The samples of one level-1 cell in one depth slice (sombra/gpu/depth_slices.hpp): their
// world-space bounds, exact min / max, and which of the cell's children they are (bit i of
// members: child i, row-major in the cell's tile, i / 32 the word).
struct Cluster {
  vec4 lo;
  vec4 hi;
  uvec2 members;  // 8 bytes of padding follow (std430 rounds the size to the vec4's alignment)
};

// A level-1 cell's clusters (cellClusters[], a uvec2 per cell, row-major over the cells):
// clusters[x .. x + y - 1]; y = 0 where it has none or they did not fit the pool (its samples are
// then decided one by one, as they are where y = 1: a lone cluster's slot is left unwritten).

#ifdef __cplusplus
static_assert(offsetof(Cluster, hi) == 16 && offsetof(Cluster, members) == 32 && sizeof(Cluster) == 48);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_VIEW_SAMPLES_VIEW_SAMPLE_CLUSTER_LAYOUT_H
