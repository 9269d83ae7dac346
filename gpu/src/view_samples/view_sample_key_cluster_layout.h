// A cluster of the Morton-keyed view-sample hierarchy (view_sample_key_hierarchy.hpp) as its
// buffers hold it, in the common subset of C++ and GLSL (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_VIEW_SAMPLES_VIEW_SAMPLE_KEY_CLUSTER_LAYOUT_H
#define SOMBRA_GPU_VIEW_SAMPLES_VIEW_SAMPLE_KEY_CLUSTER_LAYOUT_H

#include "sombra/util/glsl_subset.h"

SOMBRA_GLSL_BEGIN

// The samples of one tile (a level-1 cell of the tile hierarchy, HierarchyLevel::tile of level 1)
// in one depth slice: the tile's first pixel, x in the low 16 bits and y in the high ones, and
// which of its pixels they are (bit i of members: pixel i, row-major in the tile, i / 32 the word).
struct KeyCluster {
  uint origin;
  uint unused;
  uvec2 members;
};

#ifdef __cplusplus
static_assert(offsetof(KeyCluster, members) == 8 && sizeof(KeyCluster) == 16);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_VIEW_SAMPLES_VIEW_SAMPLE_KEY_CLUSTER_LAYOUT_H
