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
//
// Compressed IDs (hssv_octree_buffers.hpp) are decoded by the work group in parallel: it loads
// the range's varint bytes into shared memory, marks the bytes that end a varint (high bit clear),
// ranks them so that invocation k finds where its varint k starts and ends, decodes its delta, and
// an inclusive scan of delta + 1 over the invocations added to the ID before the range gives ID k.
layout(local_size_x = 64) in;  // kHssvRangeIds

const uint kRangeIds = 64;
// HssvIds::Compressed: varint bytes through the ranges' byte offsets; else one uint per ID.
layout(constant_id = 0) const bool kCompressed = true;
// A range's bytes in uints: at most 5 varint bytes per ID (32-bit deltas), 3 before its first byte.
const uint kMaxWords = (3 + 5 * kRangeIds + 3) / 4;
const uint kEndMaskWords = (4 * kMaxWords + 31) / 32;

layout(set = 0, binding = 0, std430) readonly buffer Ranges { uvec4 ranges[]; };  // as hssv_ranges writes them
layout(set = 0, binding = 1, std430) readonly buffer Header {
  uvec3 dispatchSize;
  uint rangeCount;
};
// Compressed: the octree's varint bytes, four per uint, little endian. Expanded: one ID per uint.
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

shared uint rangeWords[kMaxWords];      // the range's bytes from the uint holding its first one
shared uint endMask[kEndMaskWords];     // bit p: byte p of rangeWords ends a varint of the range
shared uint varintEnds[kRangeIds];      // byte index in rangeWords of the last byte of varint k
shared uint partialSums[2][kRangeIds];  // the scan's two buffers

uint rangeByte(uint p) { return (rangeWords[p >> 2] >> (8 * (p & 3))) & 0xFF; }

// ID k = gl_LocalInvocationID.x of a compressed range (first byte, the ID before the first, count
// | multiplicity << 16, byte count); 0 for k >= count. Every invocation of the work group calls it
// (it has barriers).
uint decodeId(uvec4 range) {
  uint t = gl_LocalInvocationID.x;
  uint count = range.z & 0xFFFF;
  uint lead = range.x & 3;
  uint byteEnd = lead + range.w;
  uint wordCount = min((byteEnd + 3) / 4, kMaxWords);
  if (t < kEndMaskWords) endMask[t] = 0;
  for (uint w = t; w < wordCount; w += kRangeIds) rangeWords[w] = ids[(range.x >> 2) + w];
  barrier();
  for (uint w = t; w < wordCount; w += kRangeIds) {
    uint word = rangeWords[w], bits = 0;
    for (uint b = 0; b < 4; ++b) {
      uint p = 4 * w + b;
      if (p >= lead && p < byteEnd && ((word >> (8 * b + 7)) & 1) == 0) bits |= 1u << b;
    }
    if (bits != 0) atomicOr(endMask[w / 8], bits << (4 * (w % 8)));
  }
  barrier();
  // The rank of each end among all ends is the index of the varint it ends.
  for (uint w = t; w < wordCount; w += kRangeIds) {
    uint bits = (endMask[w / 8] >> (4 * (w % 8))) & 0xF;
    if (bits == 0) continue;
    uint rank = bitCount(endMask[w / 8] & ((1u << (4 * (w % 8))) - 1));
    for (uint j = 0; j < w / 8; ++j) rank += bitCount(endMask[j]);
    for (uint b = 0; b < 4; ++b)
      if ((bits >> b & 1) != 0 && rank < kRangeIds) varintEnds[rank++] = 4 * w + b;
  }
  barrier();
  uint sum = 0;  // delta + 1 of varint t
  if (t < count) {
    uint start = t == 0 ? lead : varintEnds[t - 1] + 1;
    uint delta = 0;
    for (uint p = start; p <= varintEnds[t]; ++p) delta |= (rangeByte(p) & 0x7F) << (7 * (p - start));
    sum = delta + 1;
  }
  // Inclusive scan over the invocations (Hillis and Steele), alternating between two buffers.
  partialSums[0][t] = sum;
  barrier();
  uint from = 0;
  for (uint d = 1; d < kRangeIds; d <<= 1) {
    if (t >= d) sum += partialSums[from][t - d];
    from ^= 1;
    partialSums[from][t] = sum;
    barrier();
  }
  return t < count ? range.y + sum : 0;
}

void main() {
  // Uniform over the work group, so every subgroup operation and barrier below sees all its invocations.
  for (uint r = gl_WorkGroupID.x; r < rangeCount; r += gl_NumWorkGroups.x) {
    uvec4 range = ranges[r];
    bool valid = gl_LocalInvocationID.x < (range.z & 0xFFFF);
    int multiplicity = int(range.z << 8) >> 24;  // the byte at bits 16..23, sign-extended
    uint id = 0;
    if (kCompressed) id = decodeId(range);
    else if (valid) id = ids[range.x + gl_LocalInvocationID.x];
    int m = 0;
    if (valid) m = multiplicity != 0 ? multiplicity : edgeMultiplicity(instances[id]);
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
