#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_arithmetic : require
// Sec. 7.7.2, second kernel: one work group per edge range, one invocation per ID. An SE ID has
// its range's multiplicity; a PE ID is tested at the light with the reference-edge multiplicity,
// exactly as cssv_silhouette.comp.glsl computes it. A non-zero multiplicity m appends |m| encoded
// copies (instance << 1 | m < 0) for SilhouetteVolume to draw. Each subgroup reserves the copies
// of all its invocations with one atomicAdd, whatever the subgroup size.
layout(local_size_x = 64) in;  // kHssvRangeIds

layout(set = 0, binding = 0, std430) readonly buffer Ranges { uvec2 ranges[]; };  // as hssv_ranges writes them
layout(set = 0, binding = 1, std430) readonly buffer Header {
  uvec3 dispatchSize;
  uint rangeCount;
};
layout(set = 0, binding = 2, std430) readonly buffer Ids { uint ids[]; };
layout(set = 0, binding = 3, std430) readonly buffer Instances { uvec4 instances[]; };  // A, B, first opposite, count
layout(set = 0, binding = 4, std430) readonly buffer Opposites { ivec2 opposites[]; };  // triangle, order sign
layout(set = 0, binding = 5, std430) readonly buffer Planes { vec4 planes[]; };
layout(set = 0, binding = 6, std430) buffer Command { uint command[]; };  // VkDrawIndirectCommand
layout(set = 0, binding = 7, std430) writeonly buffer Copies { uint copies[]; };

layout(push_constant) uniform Parameters {
  vec4 light;
  uint verticesPerCopy;
} pc;

#include "shadow_volume_math.glslh"
#include "edge_multiplicity.glslh"

void main() {
  // Uniform over the work group, so every subgroup operation below sees all its invocations.
  for (uint r = gl_WorkGroupID.x; r < rangeCount; r += gl_NumWorkGroups.x) {
    uvec2 range = ranges[r];
    bool valid = gl_LocalInvocationID.x < (range.y & 0xFFFF);
    int multiplicity = int(range.y << 8) >> 24;  // the byte at bits 16..23, sign-extended
    uint id = 0;
    int m = 0;
    if (valid) {
      id = ids[range.x + gl_LocalInvocationID.x];
      m = multiplicity != 0 ? multiplicity : edgeMultiplicity(instances[id]);
    }
    uint n = uint(abs(m));
    uint offset = subgroupExclusiveAdd(n);
    uint total = subgroupAdd(n);
    uint first = 0;
    if (total != 0 && subgroupElect()) first = atomicAdd(command[0], total * pc.verticesPerCopy) / pc.verticesPerCopy;
    first = subgroupBroadcastFirst(first) + offset;
    uint code = (id << 1) | (m < 0 ? 1u : 0u);
    for (uint c = 0; c < n; ++c) copies[first + c] = code;
  }
}
