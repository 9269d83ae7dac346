#version 460
#extension GL_GOOGLE_include_directive : require
// Per view sample, the metric tree of the casters' shadow volumes (mtsv_method.hpp) traversed
// from the root: a node whose ball's shadow volume cannot hold the sample is skipped, the
// triangles of a reached leaf get the exact per-triangle decision of ptsv (sampleDecision(),
// segment_decision.glslh): shadowed where one shadows it, else in doubt where one may.
//
// The shadow volume of a ball (c, r) towards a point light L is the part of its cone from L
// behind the ball; towards a direction, its cylinder behind it. A sample p lies outside the ball
// and its shadow volume exactly when the segment from p to L (the ray from p towards the
// direction) passes farther than r from c: one test for both kinds of light, and a sample nearer
// the light than the ball is outside. Every point of a triangle lies in the ball of each node
// above it, so a triangle the segment crosses is never skipped; `margin` bounds the rounding of
// the distance, and sqrt(3) delta (the G-buffer's) how far the exact sample's segment lies from
// the float one's. The mask does not depend on the order of the work.
layout(local_size_x = 8, local_size_y = 8) in;

// With MethodOptions::workCounters: per sample, the balls it tests (the root's and both children's
// of every inner node it reaches) into sum kNodesSum and histogram 0, the triangles it decides into
// kTestsSum and histogram 1, and the sample into kSamplesSum (mtsv_method.hpp's keys).
layout(constant_id = 0) const bool kCountWork = false;
const uint kSamplesSum = 0u, kNodesSum = 1u, kTestsSum = 2u, kWorkSums = 3u;
#define kWorkCountersBinding 8
#include "work_counters.glslh"

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D positions;
layout(set = 0, binding = 1, r32ui) uniform readonly uimage2D triangles;
layout(set = 0, binding = 2, r8) uniform writeonly image2DArray mask;
layout(set = 0, binding = 3, std430) readonly buffer Positions { float coordinates[]; };
layout(set = 0, binding = 4, std430) readonly buffer Triangles { uint indices[]; };
// Per triangle, lightSide() for this light (light_sides.hpp).
layout(set = 0, binding = 5, std430) readonly buffer Sides { int sides[]; };
// The complete binary tree, root 0, children of n at 2n + 1 and 2n + 2, leaves from leafBase:
// per node its ball (centre, radius; radius < 0: no triangle under it) as float bits (ball()).
// Images, not storage buffers: lavapipe loads a storage buffer's value at an offset not uniform
// over the group lane by lane, each behind a branch, an image's texel for all lanes at once.
layout(set = 0, binding = 6, rgba32ui) uniform readonly uimage2D balls;
// Per leaf leafSize slots: its triangles, then kNoTriangle in those it does not fill; per slot its
// corners' float bits as corner() reads them (slotCorner()), the first one's w the triangle.
layout(set = 0, binding = 7, rgba32ui) uniform readonly uimage2D leafCorners;

#include "methods/mtsv/mtsv_constants.h"

vec4 ball(uint node) {
  return uintBitsToFloat(imageLoad(balls, ivec2(node % kBallsPerImageRow, node / kBallsPerImageRow)));
}
uvec4 slotCorner(uint slot, uint k) {
  return imageLoad(leafCorners, ivec2(3u * (slot % kSlotsPerImageRow) + k, slot / kSlotsPerImageRow));
}

#include "sombra/image/no_hit.h"
const int kMaxDepth = 32;

vec3 corner(uint triangle, uint k) {
  uint v = indices[3 * triangle + k];
  return vec3(coordinates[3 * v], coordinates[3 * v + 1], coordinates[3 * v + 2]);
}

#include "exact_orientation.glslh"
#include "segment_decision.glslh"
#include "mask_values.glslh"

// The squared distance from the ball's centre to the segment (ray) from p along `direction` to
// parameter `end` (the scaled light's 1 / w: the light; infinity for a directional one),
// inverseLength2 = 1 / |direction|^2, less the squared reach of the ball widened by `widen`: > 0,
// the segment passes outside it (NaN: not known to); +infinity for an empty ball.
float clearance(vec4 ball, vec3 p, vec3 direction, float inverseLength2, float end, float widen) {
  if (ball.w < 0.0) return 1.0 / 0.0;
  vec3 toCentre = ball.xyz - p;
  float t = min(max(dot(toCentre, direction) * inverseLength2, 0.0), end);
  vec3 away = toCentre - t * direction;
  float reach = ball.w + widen;
  return dot(away, away) - reach * reach;
}

uint testedBalls = 0u, testedTriangles = 0u;  // kCountWork

// Depth first from the root, of two children reached the nearer to the segment first, so that a
// shadowed sample tends to meet its occluder early.
uint verdictOf(inout SampleView s) {
  vec3 p = s.p, direction = s.toLight;
  float end = pc.light.w != 0.0 ? 1.0 / pc.light.w : 1.0 / 0.0;
  float inverseLength2 = 1.0 / dot(direction, direction);
  float widen = pc.margin + 1.74 * s.delta;
  if (kCountWork) ++testedBalls;
  if (clearance(ball(0u), p, direction, inverseLength2, end, widen) > 0.0) return kLit;
  uint verdict = kLit;
  uint stack[kMaxDepth];
  int depth = 0;
  stack[0] = 0u;
  while (depth >= 0) {
    uint node = stack[depth--];
    if (node < pc.leafBase) {
      if (kCountWork) testedBalls += 2u;
      uint left = 2u * node + 1u, right = left + 1u;
      float leftClearance = clearance(ball(left), p, direction, inverseLength2, end, widen);
      float rightClearance = clearance(ball(right), p, direction, inverseLength2, end, widen);
      bool reachLeft = !(leftClearance > 0.0), reachRight = !(rightClearance > 0.0);
      bool leftFirst = !(rightClearance < leftClearance);
      if (reachLeft && reachRight) {
        stack[++depth] = leftFirst ? right : left;
        stack[++depth] = leftFirst ? left : right;
      } else if (reachLeft || reachRight) {
        stack[++depth] = reachLeft ? left : right;
      }
      continue;
    }
    uint first = (node - pc.leafBase) * pc.leafSize;
    for (uint i = first; i < first + pc.leafSize; ++i) {
      uvec4 a = slotCorner(i, 0u);
      uint triangle = a.w;
      if (triangle == kNoTriangle) break;
      vec3 c[3] = vec3[3](uintBitsToFloat(a.xyz), uintBitsToFloat(slotCorner(i, 1u).xyz),
                          uintBitsToFloat(slotCorner(i, 2u).xyz));
      if (kCountWork) ++testedTriangles;
      verdict = combined(verdict, sampleDecisionWithCorners(s, triangle, sides[triangle], c));
      if (verdict == kShadow) return kShadow;
    }
  }
  return verdict;
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(positions)))) return;
  uint own = imageLoad(triangles, pixel).r;
  uint verdict = kLit;
  if (own != kNoHit) {
    SampleView s = sampleView(imageLoad(positions, pixel), own);
    verdict = verdictOf(s);
    countWork(kSamplesSum, 1u);
    countWork(kNodesSum, testedBalls);
    countWork(kTestsSum, testedTriangles);
    countSampleWork(kWorkSums, 0u, testedBalls);
    countSampleWork(kWorkSums, 1u, testedTriangles);
  }
  imageStore(mask, ivec3(pixel, pc.maskLayer),
             vec4(verdict == kShadow ? kMaskShadow : (verdict == kDoubt ? kMaskDoubt : kMaskLit)));
}
