// The push constants of dpsv's shaders (dpsv_common.glslh), in the common subset of C++ and GLSL
// (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_METHODS_DPSV_DPSV_CONSTANTS_H
#define SOMBRA_GPU_METHODS_DPSV_DPSV_CONSTANTS_H

#include "glsl/light_constants.h"

SOMBRA_GLSL_BEGIN

// The traversal's copy of the tree (dpsv_nodes.glslh): kTexelsPerNode texels of an rgba32ui
// image kNodeImageWidth wide per node.
SOMBRA_CONST uint kNodeImageWidth = 4096u;
SOMBRA_CONST uint kTexelsPerNode = 3u;
// Nodes per record of the TOP tree: node 4 t + k is record t's edge k (k < 3) or its cap (k = 3).
SOMBRA_CONST uint kNodesPerRecord = 4u;

SOMBRA_PUSH_CONSTANTS(DpsvConstants)
  SOMBRA_LIGHT_CONSTANTS
  uvec2 size;  // of the G-buffer
  uint triangleCount;
  uint maskLayer;
  float scale;        // the scene's largest absolute local coordinate
  float depthMargin;  // lightDepth()'s rounding, in its units
  // The insertion order: a fixed pseudo-random permutation of the triangle indices, which are
  // below 2^indexBits (dpsv_frusta.comp.glsl).
  uint indexBits;
  uint round;      // the listed round a dispatch of dpsv_build.comp.glsl takes
  uint maxGroups;  // the most work groups of an indirect dispatch: maxComputeWorkGroupCount[0] or fewer
  uint listedRounds;  // the build's rounds that take a dispatch each: kListedRounds, or 0 for a small scene
  // Device addresses (low word, high word) of the tree, the scene's positions and its triangles'
  // indices, which the build reads as gathers (dpsv_insert.glslh).
  uvec2 treeAddress;
  uvec2 positionsAddress;
  uvec2 indicesAddress;
  // The insertion order's keys [x, y) that the frusta pass (x = 0) or a phase's listing lists for
  // the build (dpsv_phase.comp.glsl).
  uvec2 keys;
SOMBRA_END_PUSH_CONSTANTS(pc)

#ifdef __cplusplus
static_assert(offsetof(DpsvConstants, size) == 48 && offsetof(DpsvConstants, triangleCount) == 56 &&
              offsetof(DpsvConstants, maskLayer) == 60 && offsetof(DpsvConstants, scale) == 64 &&
              offsetof(DpsvConstants, depthMargin) == 68 && offsetof(DpsvConstants, indexBits) == 72 &&
              offsetof(DpsvConstants, round) == 76 && offsetof(DpsvConstants, maxGroups) == 80 &&
              offsetof(DpsvConstants, listedRounds) == 84 && offsetof(DpsvConstants, treeAddress) == 88 &&
              offsetof(DpsvConstants, positionsAddress) == 96 && offsetof(DpsvConstants, indicesAddress) == 104 &&
              offsetof(DpsvConstants, keys) == 112 && sizeof(DpsvConstants) == 128);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_METHODS_DPSV_DPSV_CONSTANTS_H
