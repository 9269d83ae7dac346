#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_KHR_shader_subgroup_arithmetic : require
// Sec. 7.7.2, second kernel: one work group per edge range (a group of the light's path), 64 of
// its IDs at a time, one invocation per ID. An SE ID has its group's multiplicity; a PE ID is
// tested at the light with the reference-edge multiplicity, exactly as cssv_silhouette.comp.glsl
// computes it. A non-zero multiplicity m appends |m| encoded copies (instance << 1 | m < 0) for
// SilhouetteVolume to draw. Each subgroup reserves the copies of all its invocations with one
// atomicAdd, whatever the subgroup size.
//
// Compressed IDs (nibble varints of the deltas, hssv_octree_buffers.hpp) are decoded by the work
// group in parallel, up to 64 at a time: it loads the next nibbles into shared memory,
// marks the nibbles that end a varint (high bit clear), ranks the marks so that invocation k finds
// where varint k starts and ends and decodes its delta, and an inclusive scan of delta + 1 over the
// invocations, added to the ID before them, gives ID k.
layout(local_size_x = 64) in;

const uint kChunkIds = 64;  // IDs per step, one per invocation
// HssvIds::Compressed: nibble varints; else one uint per ID.
layout(constant_id = 0) const bool kCompressed = true;
// The nibbles loaded per step, in uints: 256, room for 64 varints of up to 3.9 nibbles on
// average (Sponza's take 3.4). A step decodes the varints that end inside them, up to 64 and at
// least 22 (a 32-bit delta takes at most 11 nibbles, 7 may come before the first).
const uint kMaxWords = 32;
const uint kEndMaskWords = (8 * kMaxWords + 31) / 32;

// where the group's IDs begin and end (nibble or ID index), multiplicity & 0xFF (0: PE), unused
layout(set = 0, binding = 0, std430) readonly buffer Ranges { uvec4 ranges[]; };
layout(set = 0, binding = 1, std430) readonly buffer Header {
  uvec3 dispatchSize;
  uint rangeCount;
};
// Compressed: the nibble varints, eight per uint, the first in the low bits. Expanded: one ID per uint.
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

shared uint chunkWords[kMaxWords];       // the nibbles from the uint holding the chunk's first one
shared uint endMask[kEndMaskWords];      // bit p: nibble p of chunkWords ends a varint
shared uint varintEnds[kChunkIds];       // nibble index in chunkWords of the last nibble of varint k
shared uint partialSums[kChunkIds];      // the scan: inclusive sums within blocks of 8 invocations
shared uint blockSums[kChunkIds / 8];    // the scan: the blocks' totals

uint chunkNibble(uint p) { return (chunkWords[p >> 3] >> (4 * (p & 7))) & 0xF; }

// Decodes the next IDs (up to 64) of a compressed group whose nibbles end at `end`, from nibble
// `cursor` on, the ID before them being `previous`: returns this invocation's ID (0 past the
// group's end) and how many IDs there were, and advances cursor and previous past them. Every
// invocation of the work group calls it with the same arguments (it has barriers); endMask is
// zero on entry and on return. Four barriers per call: llvmpipe runs each as a loop over the
// work group's subgroups.
uint decodeChunk(inout uint cursor, inout uint previous, uint end, out uint count) {
  uint t = gl_LocalInvocationID.x;
  uint firstWord = cursor >> 3, lead = cursor & 7;
  uint limit = end - 8 * firstWord;  // the group's end, in chunkWords nibbles
  uint wordCount = min(kMaxWords, (end + 7) / 8 - firstWord);
  for (uint w = t; w < wordCount; w += kChunkIds) {
    uint word = ids[firstWord + w], bits = 0;
    chunkWords[w] = word;
    for (uint b = 0; b < 8; ++b) {
      uint p = 8 * w + b;
      if (p >= lead && p < limit && ((word >> (4 * b + 3)) & 1) == 0) bits |= 1u << b;
    }
    if (bits != 0) atomicOr(endMask[w / 4], bits << (8 * (w % 4)));
  }
  barrier();
  // The rank of each end among all ends is the index of the varint it ends.
  for (uint w = t; w < wordCount; w += kChunkIds) {
    uint bits = (endMask[w / 4] >> (8 * (w % 4))) & 0xFF;
    if (bits == 0) continue;
    uint rank = bitCount(endMask[w / 4] & ((1u << (8 * (w % 4))) - 1));
    for (uint j = 0; j < w / 4; ++j) rank += bitCount(endMask[j]);
    for (uint b = 0; b < 8; ++b)
      if ((bits >> b & 1) != 0 && rank < kChunkIds) varintEnds[rank++] = 8 * w + b;
  }
  uint ends = 0;
  for (uint j = 0; j < kEndMaskWords; ++j) ends += bitCount(endMask[j]);
  count = min(ends, kChunkIds);
  barrier();
  if (t < kEndMaskWords) endMask[t] = 0;  // read above only
  uint sum = 0;  // delta + 1 of varint t
  if (t < count) {
    uint start = t == 0 ? lead : varintEnds[t - 1] + 1;
    uint delta = 0;
    for (uint p = start; p <= varintEnds[t]; ++p) delta |= (chunkNibble(p) & 7) << (3 * (p - start));
    sum = delta + 1;
  }
  // Inclusive scan over the invocations: eight invocations each scan a block of eight, then every
  // invocation adds the totals of the blocks before its own.
  partialSums[t] = sum;
  barrier();
  if (t < kChunkIds / 8) {
    uint total = 0;
    for (uint i = 8 * t; i < 8 * t + 8; ++i) {
      total += partialSums[i];
      partialSums[i] = total;
    }
    blockSums[t] = total;
  }
  barrier();
  uint before = 0, all = 0;
  for (uint b = 0; b < kChunkIds / 8; ++b) {
    before += b < t / 8 ? blockSums[b] : 0;
    all += blockSums[b];
  }
  uint id = t < count ? previous + before + partialSums[t] : 0;
  previous += all;
  cursor = 8 * firstWord + varintEnds[count - 1] + 1;
  return id;
}

void main() {
  uint t = gl_LocalInvocationID.x;
  if (kCompressed) {
    if (t < kEndMaskWords) endMask[t] = 0;
    barrier();
  }
  // Uniform over the work group, so every subgroup operation and barrier below sees all its invocations.
  for (uint r = gl_WorkGroupID.x; r < rangeCount; r += gl_NumWorkGroups.x) {
    uvec4 range = ranges[r];
    int multiplicity = int(range.z << 24) >> 24;  // sign-extended
    uint previous = 0xFFFFFFFFu;  // the first delta counts from -1
    for (uint cursor = range.x; cursor < range.y;) {
      uint id = 0, count;
      if (kCompressed) {
        id = decodeChunk(cursor, previous, range.y, count);
      } else {
        count = min(kChunkIds, range.y - cursor);
        if (t < count) id = ids[cursor + t];
        cursor += count;
      }
      int m = 0;
      if (t < count) m = multiplicity != 0 ? multiplicity : edgeMultiplicity(instances[id]);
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
}
