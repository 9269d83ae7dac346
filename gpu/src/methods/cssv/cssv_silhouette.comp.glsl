#version 460
#extension GL_GOOGLE_include_directive : require
// Ch. 8.2: one invocation per edge instance. Its multiplicity is the sum over its opposite
// triangles of facing(plane, light) times the order sign (reference-edge algorithm, the same
// float test as the CPU's facing()); a non-zero one appends |m| encoded copies
// (instance << 1 | m < 0) for SilhouetteVolume to draw.
layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Instances { uvec4 instances[]; };  // A, B, first opposite, count
layout(set = 0, binding = 1, std430) readonly buffer Opposites { ivec2 opposites[]; };  // triangle, order sign
layout(set = 0, binding = 2, std430) readonly buffer Planes { vec4 planes[]; };
layout(set = 0, binding = 3, std430) buffer Command { uint command[]; };  // VkDrawIndirectCommand
layout(set = 0, binding = 4, std430) writeonly buffer Copies { uint copies[]; };

#include "methods/cssv/cssv_constants.h"

#include "linear_invocation.glslh"
#include "shadow_volume_math.glslh"
#include "edge_multiplicity.glslh"

void main() {
  uint i = linearInvocation();
  if (i >= pc.count) return;
  int m = edgeMultiplicity(instances[i]);
  if (m == 0) return;
  uint n = uint(abs(m));
  uint first = atomicAdd(command[0], n * pc.verticesPerCopy) / pc.verticesPerCopy;
  uint code = (i << 1) | (m < 0 ? 1u : 0u);
  for (uint c = 0; c < n; ++c) copies[first + c] = code;
}
