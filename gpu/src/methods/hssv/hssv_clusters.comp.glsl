#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_arithmetic : require
// hssv's silhouette over its edge clusters (hssv_edge_clusters.hpp), second kernel: dispatched
// indirectly over the list hssv_cluster_list.comp.glsl wrote, a work group per listed cluster of
// 64 slots (striding over the list where it is longer than the dispatch). Each slot's edge
// instance has the multiplicity cssv's kernel gives it, the same facing() of the same planes
// times the same order signs: a bounded cluster's from the copy of its two opposite planes in
// slot order, another's from the adjacency (edgeMultiplicity()). A non-zero one appends |m|
// encoded copies (instance << 1 | m < 0) for SilhouetteVolume to draw.
layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Instances { uvec4 instances[]; };  // A, B, first opposite, count
layout(set = 0, binding = 1, std430) readonly buffer Opposites { ivec2 opposites[]; };  // triangle, order sign
layout(set = 0, binding = 2, std430) readonly buffer Planes { vec4 planes[]; };
// instance << 2 | (o0 < 0) << 1 | (o1 < 0) per slot, ~0u: none
layout(set = 0, binding = 3, std430) readonly buffer Slots { uint slots[]; };
// a bounded cluster's slot s: its instance's opposite planes at 2 s, 2 s + 1
layout(set = 0, binding = 4, std430) readonly buffer SlotPlanes { vec4 slotPlanes[]; };
layout(set = 0, binding = 5, std430) readonly buffer List { uint list[]; };
layout(set = 0, binding = 6, std430) readonly buffer Header {
  uvec3 dispatchSize;
  uint listLength;
};
layout(set = 0, binding = 7, std430) buffer Command { uint command[]; };  // VkDrawIndirectCommand
layout(set = 0, binding = 8, std430) writeonly buffer Copies { uint copies[]; };

#include "methods/hssv/hssv_clusters_constants.h"

#include "shadow_volume_math.glslh"
#include "edge_multiplicity.glslh"
#include "subgroup_copies.glslh"

int orderSign(uint bit) { return bit != 0 ? -1 : 1; }

void main() {
  // Uniform over the work group, so every subgroup operation below sees all its invocations.
  for (uint e = gl_WorkGroupID.x; e < listLength; e += gl_NumWorkGroups.x) {
    uint cluster = list[e];
    uint slot = cluster * gl_WorkGroupSize.x + gl_LocalInvocationID.x;
    uint word = slots[slot];
    int m = 0;
    if (word != 0xFFFFFFFFu) {
      if (cluster < pc.boundedClusters) {
        m = orderSign(word & 2u) * facing(slotPlanes[2 * slot], pc.light);
        m += orderSign(word & 1u) * facing(slotPlanes[2 * slot + 1], pc.light);
      } else {
        m = edgeMultiplicity(instances[word >> 2]);
      }
    }
    appendCopiesBySubgroup(word >> 2, m);
  }
}
