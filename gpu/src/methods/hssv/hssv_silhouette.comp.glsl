#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_arithmetic : require
// Sec. 7.7.2, second kernel: one work group per edge range (a piece of at most kPieceIds IDs of a
// group of the light's path, hssv_octree_buffers.hpp), 64 of its IDs at a time, one invocation
// per ID. An SE ID has its group's multiplicity; a PE ID is tested at the light with the
// reference-edge multiplicity from its slot planes (the CPU's
// InstancePlanes: its triangles' planes times their order signs, zero planes in unused slots),
// exactly the sum cssv_silhouette.comp.glsl computes, from one read where cssv reads the instance,
// its opposites and their planes (scattered reads are what a PE test costs). A non-zero
// multiplicity m appends |m| encoded copies (instance << 1 | m < 0) for SilhouetteVolume to draw,
// each subgroup's with one atomicAdd (subgroup_copies.glslh).
//
// Compressed IDs come in blocks of up to 64 (hssv_octree_buffers.hpp): a block's first ID, its
// width and count, then every ID's offset from the first in that many bits, so that each
// invocation decodes its own ID from a word or two, with no barrier and no scan.
layout(local_size_x = 64) in;

const uint kChunkIds = 64;  // IDs per step, one per invocation (a compressed block holds as many)
// HssvIds::Compressed: blocks of offsets; else one uint per ID.
layout(constant_id = 0) const bool kCompressed = true;
// Whether the octree's IDs fill more than the first ID buffer.
layout(constant_id = 1) const bool kSeveralIdBuffers = false;

// where the piece's IDs begin and end in its ID buffer (word or ID index), multiplicity & 0xFF
// (0: PE), the ID buffer
layout(set = 0, binding = 0, std430) readonly buffer Ranges { uvec4 ranges[]; };
layout(set = 0, binding = 1, std430) readonly buffer Header {
  uvec3 dispatchSize;
  uint rangeCount;
};
// The ID buffers (HssvOctreeBuffers::kMaxIdBuffers; the unused ones bind the first). Compressed:
// the blocks. Expanded: one ID per uint.
layout(set = 0, binding = 2, std430) readonly buffer Ids0 { uint ids0[]; };
layout(set = 0, binding = 3, std430) readonly buffer Ids1 { uint ids1[]; };
layout(set = 0, binding = 4, std430) readonly buffer Ids2 { uint ids2[]; };
layout(set = 0, binding = 5, std430) readonly buffer Ids3 { uint ids3[]; };
layout(set = 0, binding = 6, std430) readonly buffer SlotPlanes { vec4 slotPlanes[]; };  // slotCount per instance
layout(set = 0, binding = 7, std430) buffer Command { uint command[]; };  // VkDrawIndirectCommand
layout(set = 0, binding = 8, std430) writeonly buffer Copies { uint copies[]; };

#include "methods/hssv/hssv_silhouette_constants.h"

#include "shadow_volume_math.glslh"
#include "subgroup_copies.glslh"

int slotMultiplicity(uint instance) {
  int m = 0;
  for (uint s = 0; s < pc.slotCount; ++s) m += facing(slotPlanes[instance * pc.slotCount + s], pc.light);
  return m;
}

// Word i of ID buffer b, the same for the whole work group (its range's).
uint idWord(uint b, uint i) {
  if (!kSeveralIdBuffers || b == 0) return ids0[i];
  if (b == 1) return ids1[i];
  if (b == 2) return ids2[i];
  return ids3[i];
}

// ID t of the compressed block at word `block` of ID buffer b (t below its count): its first ID
// plus the t-th offset of `width` bits, least significant first, from the words after its two
// header words.
uint blockId(uint b, uint block, uint width, uint t) {
  if (width == 0) return idWord(b, block);
  uint bit = t * width;
  uint word = block + 2 + bit / 32, shift = bit % 32;
  uint bits = idWord(b, word) >> shift;
  if (shift + width > 32) bits |= idWord(b, word + 1) << (32 - shift);
  return idWord(b, block) + (bits & ((1u << width) - 1u));
}

void main() {
  uint t = gl_LocalInvocationID.x;
  // Uniform over the work group, so every subgroup operation below sees all its invocations.
  for (uint r = gl_WorkGroupID.x; r < rangeCount; r += gl_NumWorkGroups.x) {
    uvec4 range = ranges[r];
    int multiplicity = int(range.z << 24) >> 24;  // sign-extended
    for (uint cursor = range.x; cursor < range.y;) {
      uint id = 0, count;
      if (kCompressed) {
        uint info = idWord(range.w, cursor + 1);  // width | count << 8
        uint width = info & 0xFFu;
        count = info >> 8;
        if (t < count) id = blockId(range.w, cursor, width, t);
        cursor += 2 + (count * width + 31) / 32;
      } else {
        count = min(kChunkIds, range.y - cursor);
        if (t < count) id = idWord(range.w, cursor + t);
        cursor += count;
      }
      int m = 0;
      if (t < count) m = multiplicity != 0 ? multiplicity : slotMultiplicity(id);
      appendCopiesBySubgroup(id, m);
    }
  }
}
