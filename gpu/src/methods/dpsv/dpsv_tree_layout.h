// The records of dpsv's TOP tree and of its build (dpsv_common.glslh) as their storage buffers
// hold them, one per triangle and one for the root, in the common subset of C++ and GLSL
// (sombra/util/glsl_subset.h): the shaders' structs and the C++ buffer sizes.
#ifndef SOMBRA_GPU_METHODS_DPSV_DPSV_TREE_LAYOUT_H
#define SOMBRA_GPU_METHODS_DPSV_DPSV_TREE_LAYOUT_H

#include "sombra/util/glsl_subset.h"

SOMBRA_GLSL_BEGIN

// A triangle's part of the tree: its frustum's planes and bounds (shadowFrustum()'s), and its
// nodes' links.
struct TreeTriangle {
  vec4 planes[4];
  vec4 outer;
  uvec4 subtreeDepth;  // per node: floatBitsToUint of the least lightDepth() under it (never negative)
  uint slots[7];       // triangle indices, kEmpty
  uint parent;         // the slot holding it: kSlotsPerTriangle * triangle + slot
};

// What only the build uses, per triangle and for the root.
struct BuildState {
  uint candidates[7];  // the least order key asking for each slot, the round's parity in bit 31
  uint state;    // kAbsent, kPending, kAsking, kInserted or kCovered (dpsv_common.glslh)
  uint cursor;   // the slot it goes on from
  float depth;   // a lower bound of lightDepth() over the triangle
  uint rewound;  // shadowFrustum()'s, 2 where the light's side is not known (lightSide())
  uint order;    // the insertion order's key, unique
};

// The build's rounds (dpsv_build.comp.glsl) go over lists of the triangles pending in them: a
// RoundList per listed round and one more, the count of the last dispatch's first round, then two
// lists of triangle indices, round r's at (r % 2) * triangleCount. 22 rounds build the anchor
// scene's tree, 26 Sponza's, 36-42 the dragon's, 147 the Conference room's (docs/PERFORMANCE.md).
// A scene of fewer than kListedMinTriangles takes every round in one work group: its lists would
// fill few work groups, and each dispatch costs (most under the validation layer: the tests'
// scenes of a few dozen triangles and many lights took 1.45x main's time with 32 dispatches a
// light).
SOMBRA_CONST uint kListedRounds = 32u;
SOMBRA_CONST uint kListedMinTriangles = 1024u;
struct RoundList {
  uint count;
  uint groups[3];  // the work groups that take the list: a VkDispatchIndirectCommand
};

// The crossings buffer: per triangle kCrossingsPerTriangle uints, floatBitsToUint of -low and
// high for each of its three edge nodes (dpsv_common.glslh).
SOMBRA_CONST uint kCrossingsPerTriangle = 6u;

#ifdef __cplusplus
static_assert(offsetof(TreeTriangle, outer) == 64 && offsetof(TreeTriangle, subtreeDepth) == 80 &&
              offsetof(TreeTriangle, slots) == 96 && offsetof(TreeTriangle, parent) == 124 &&
              sizeof(TreeTriangle) == 128);
static_assert(offsetof(BuildState, state) == 28 && offsetof(BuildState, depth) == 36 &&
              offsetof(BuildState, order) == 44 && sizeof(BuildState) == 48);
static_assert(offsetof(RoundList, groups) == 4 && sizeof(RoundList) == 16);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_METHODS_DPSV_DPSV_TREE_LAYOUT_H
