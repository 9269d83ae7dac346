// hssv_cluster_list.comp.glsl's push constants, in the common subset of C++ and GLSL
// (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_METHODS_HSSV_HSSV_CLUSTER_LIST_CONSTANTS_H
#define SOMBRA_GPU_METHODS_HSSV_HSSV_CLUSTER_LIST_CONSTANTS_H

#include "sombra/util/glsl_subset.h"

SOMBRA_GLSL_BEGIN

SOMBRA_PUSH_CONSTANTS(HssvClusterListConstants)
  vec4 light;
  uint clusterCount;
  uint boundedClusters;  // clusters [0, boundedClusters) have a bound
  uint maxWorkGroups;    // the most work groups of the second kernel's dispatch
SOMBRA_END_PUSH_CONSTANTS(pc)

#ifdef __cplusplus
static_assert(offsetof(HssvClusterListConstants, clusterCount) == 16 &&
              offsetof(HssvClusterListConstants, boundedClusters) == 20 &&
              offsetof(HssvClusterListConstants, maxWorkGroups) == 24 && sizeof(HssvClusterListConstants) == 32);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_METHODS_HSSV_HSSV_CLUSTER_LIST_CONSTANTS_H
