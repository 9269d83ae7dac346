#version 460
#extension GL_GOOGLE_include_directive : require
// Deep primitive map lookup: each G-buffer sample finds its texel of the light-space grid and
// tests the triangles of the texel's list and of its face's list with the exact decision
// (segment_decision.glslh), their corners and sides read from the grid's triangle image
// (triangle_image.glslh): shadowed where one shadows it, else in doubt where one may.
// The list holds every triangle whose cone from the light comes within pc.margin of the texel, so
// it holds every triangle that can shadow a sample whose texel coordinates (its exact position's,
// within its error) are known to within pc.margin / 2. A sample known less well tests the lists
// of every texel its error box meets instead (errorBoxTexels() of light_grid.glslh). A box over
// more than kSpannedTexels texels a side, past the face, of unknown error, or a list that
// overflowed, tests every triangle instead. kSpannedTexels is 16, as ofts': a texel costs a list
// of a few triangles, every triangle thousands (on the anchor's first three frames 4 left 32-54
// samples a frame testing all 8,450 triangles, some 30% of the decisions; 16 leaves 18-35).
// Either way the mask is the every-triangle mask, whatever the grid.
layout(local_size_x = 8, local_size_y = 8) in;

// With MethodOptions::workCounters: per sample, the triangles it decides into sum kTestsSum and
// histogram 0, the length of the lists it reads (its box's texels' and its face's, whole, however soon
// it stops; 0 where it tests every triangle) into kListSum and histogram 1, the sample into
// kSamplesSum, and a sample that tests every triangle into kEveryTriangleSum (dpm_method.hpp's keys).
layout(constant_id = 0) const bool kCountWork = false;
const uint kSamplesSum = 0u, kTestsSum = 1u, kListSum = 2u, kEveryTriangleSum = 3u, kWorkSums = 4u;

#include "light_grid.glslh"
#include "light_grid_lists.glslh"

layout(set = 0, binding = 7, rgba32f) uniform readonly image2D positions;
layout(set = 0, binding = 8, r32ui) uniform readonly uimage2D triangles;
layout(set = 0, binding = 9, r8) uniform writeonly image2DArray mask;
#define kWorkCountersBinding 10
#include "work_counters.glslh"
#define kTriangleImageBinding 11
#include "triangle_image.glslh"

#include "exact_orientation.glslh"
#include "segment_decision.glslh"
#include "mask_values.glslh"

#include "sombra/image/no_hit.h"

const uint kSpannedTexels = 16u;

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(uvec2(pixel), uvec2(imageSize(positions))))) return;
  uint own = imageLoad(triangles, pixel).r;
  uint verdict = kLit;
  if (own != kNoHit) {
    vec4 position = imageLoad(positions, pixel);
    SampleView s = sampleView(position, own);
    vec3 d = lightRelative(s.p);
    uint face = faceOf(d);
    vec3 w = faceCoordinates(d, face);
    vec2 uv = w.xy / w.z;
    float err = projectionError(w, sampleWError(s.delta));
    uvec2 first, last;
    bool known = errorBoxTexels(uv, err, kSpannedTexels, first, last);
    uint faceList = faceListIndex(face);
    uint tests = 0u, listed = 0u;  // kCountWork
    bool listsHold = known && !listOverflowed(faceList);
    for (uint y = first.y; listsHold && y <= last.y; ++y)
      for (uint x = first.x; x <= last.x; ++x) listsHold = listsHold && !listOverflowed(cellIndex(face, uvec2(x, y)));
    // The triangles to decide, one call of the decision (its inlined copies were the shader's
    // size): the lists of the box's texels row by row, then the face's list; or every triangle.
    uvec2 texel = first;
    uint node = listsHold ? heads[cellIndex(face, texel)] : kEmpty;
    bool faceListTaken = false;
    for (uint t = 0u; verdict != kShadow; ++tests) {
      uint triangle;
      if (listsHold) {
        while (node == kEmpty && !faceListTaken) {
          texel.x = texel.x < last.x ? texel.x + 1u : first.x;
          texel.y += texel.x == first.x ? 1u : 0u;
          faceListTaken = texel.y > last.y;
          node = heads[faceListTaken ? faceList : cellIndex(face, texel)];
        }
        if (node == kEmpty) break;
        uvec2 link = nodes[node];
        triangle = link.x;
        node = link.y;
      } else {
        if (t >= pc.triangleCount) break;
        triangle = t++;
      }
      vec3 c[3];
      int side = imageTriangle(triangle, c);
      verdict = combined(verdict, sampleDecisionWithCorners(s, triangle, side, c));
    }
    if (kCountWork) {
      if (listsHold) {
        for (uint y = first.y; y <= last.y; ++y)
          for (uint x = first.x; x <= last.x; ++x)
            for (uint node = heads[cellIndex(face, uvec2(x, y))]; node != kEmpty; node = nodes[node].y) ++listed;
        for (uint node = heads[faceList]; node != kEmpty; node = nodes[node].y) ++listed;
      }
      countWork(kSamplesSum, 1u);
      countWork(kTestsSum, tests);
      countWork(kListSum, listed);
      countWork(kEveryTriangleSum, listsHold ? 0u : 1u);
      countSampleWork(kWorkSums, 0u, tests);
      countSampleWork(kWorkSums, 1u, listed);
    }
  }
  imageStore(mask, ivec3(pixel, pc.maskLayer),
             vec4(verdict == kShadow ? kMaskShadow : (verdict == kDoubt ? kMaskDoubt : kMaskLit)));
}
