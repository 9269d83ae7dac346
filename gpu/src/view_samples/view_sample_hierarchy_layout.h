// The layout of the view-sample hierarchy's level table and boxes (view_sample_hierarchy.hpp), as
// its buffers hold them, in the common subset of C++ and GLSL (sombra/util/glsl_subset.h).
#ifndef SOMBRA_GPU_VIEW_SAMPLES_VIEW_SAMPLE_HIERARCHY_LAYOUT_H
#define SOMBRA_GPU_VIEW_SAMPLES_VIEW_SAMPLE_HIERARCHY_LAYOUT_H

#include "sombra/util/glsl_subset.h"

SOMBRA_GLSL_BEGIN

// One level. Level 0 is the W x H grid of samples; level k >= 1 a grid of tiles, each covering a
// tile.x x tile.y block of level k - 1 (tile.x * tile.y is the branching factor at every level),
// up to a single tile.
struct HierarchyLevel {
  uvec2 size;            // grid cells
  uvec2 tile;            // children per cell, level >= 1 (1 x 1 at level 0)
  uvec2 footprintShift;  // log2 of the samples per cell side: a sample's cell is its pixel >> this
  uint boxOffset;        // level >= 1: its first box in boxes[], kBoxesPerCell per cell
  uint markOffset;       // the first word of its bits (one per cell) in a method's marks[]
};

// World-space bounds of non-background samples; lo.x > hi.x when there are none. A cell of
// level >= 1 has kBoxesPerCell, whose union holds its samples (its children split in two at the
// middle of their longest side).
struct HierarchyBox {
  vec4 lo;
  vec4 hi;
};

SOMBRA_CONST uint kBoxesPerCell = 2u;

// The boxes live in an rgba32ui image kBoxImageWidth texels wide (view_sample_hierarchy.glslh),
// a cell's two in kTexelsPerCell texels: the cell whose first box is b has texels j = 3 b / 2 to
// j + 2 at (j % kBoxImageWidth, j / kBoxImageWidth), the float bits of the near box's lo and hi,
// then the far one's, twelve coordinates in a row (a cell test is three texel loads, not the four
// of a texel per lo and hi).
SOMBRA_CONST uint kBoxImageWidth = 4096u;
SOMBRA_CONST uint kTexelsPerCell = 3u;

#ifdef __cplusplus
static_assert(offsetof(HierarchyLevel, tile) == 8 && offsetof(HierarchyLevel, footprintShift) == 16 &&
              offsetof(HierarchyLevel, boxOffset) == 24 && offsetof(HierarchyLevel, markOffset) == 28 &&
              sizeof(HierarchyLevel) == 32);
static_assert(offsetof(HierarchyBox, hi) == 16 && sizeof(HierarchyBox) == 32);
#endif

SOMBRA_GLSL_END

#endif  // SOMBRA_GPU_VIEW_SAMPLES_VIEW_SAMPLE_HIERARCHY_LAYOUT_H
