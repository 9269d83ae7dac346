// hssv_clusters.comp.glsl's push constants, in the common subset of C++ and GLSL
// (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_METHODS_HSSV_HSSV_CLUSTERS_CONSTANTS_H
#define SOMBRA_GPU_METHODS_HSSV_HSSV_CLUSTERS_CONSTANTS_H

#include "sombra/util/glsl_subset.h"

SOMBRA_GLSL_BEGIN

SOMBRA_PUSH_CONSTANTS(HssvClustersConstants)
  vec4 light;
  uint boundedClusters;  // clusters [0, boundedClusters) have a bound
  uint verticesPerCopy;
SOMBRA_END_PUSH_CONSTANTS(pc)

#ifdef __cplusplus
static_assert(offsetof(HssvClustersConstants, boundedClusters) == 16 &&
              offsetof(HssvClustersConstants, verticesPerCopy) == 20 && sizeof(HssvClustersConstants) == 32);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_METHODS_HSSV_HSSV_CLUSTERS_CONSTANTS_H
