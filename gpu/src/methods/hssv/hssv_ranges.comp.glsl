#version 460
// Sec. 7.7.2, first kernel: one work group walks the light's path from its lowest voxel to the
// root and writes an edge range for every group of a path node whose mask holds the path's child
// slot (the lowest voxel's groups all have mask 0xFF), split into ranges of at most kRangeIds IDs
// (the group's chunks, hssv_octree_buffers.hpp). It also writes the indirect dispatch of the
// second kernel: one work group per range, at most maxWorkGroups (that kernel strides over the rest).
layout(local_size_x = 64) in;

const uint kRangeIds = 64;  // kHssvRangeIds, hssv_silhouette's local_size_x
// HssvIds::Compressed: ranges locate varint bytes through the chunk table; else expanded IDs.
layout(constant_id = 0) const bool kCompressed = true;

layout(set = 0, binding = 0, std430) readonly buffer NodeFirstGroup { uint nodeFirstGroup[]; };
// mask | (multiplicity & 0xFF) << 8 (0: PE), ID count, first chunk (compressed) or first ID index, unused
layout(set = 0, binding = 1, std430) readonly buffer Groups { uvec4 groups[]; };
// Compressed: byte offset of the chunk's first varint, the ID before it
layout(set = 0, binding = 2, std430) readonly buffer Chunks { uvec2 chunks[]; };
// Compressed: first byte, the ID before the first, ID count | (multiplicity & 0xFF) << 16, byte count.
// Expanded: first ID index, 0, ID count | (multiplicity & 0xFF) << 16, 0.
layout(set = 0, binding = 3, std430) writeonly buffer Ranges { uvec4 ranges[]; };
layout(set = 0, binding = 4, std430) writeonly buffer Header {
  uvec3 dispatchSize;  // VkDispatchIndirectCommand of the second kernel
  uint rangeCount;
};

layout(push_constant) uniform Parameters {
  uint lowestVoxel;  // node index (geometry.hpp numbering), chosen on the CPU by lowestVoxel()
  uint maxWorkGroups;
} pc;

shared uint sharedRangeCount;

void main() {
  uint t = gl_LocalInvocationID.x;
  if (t == 0) sharedRangeCount = 0;
  barrier();
  uint node = pc.lowestVoxel;
  uint childBit = 0xFF;
  for (;;) {
    for (uint g = nodeFirstGroup[node] + t; g < nodeFirstGroup[node + 1]; g += gl_WorkGroupSize.x) {
      uvec4 group = groups[g];
      if ((group.x & childBit) == 0) continue;
      uint n = (group.y + kRangeIds - 1) / kRangeIds;
      uint r = atomicAdd(sharedRangeCount, n);
      uint multiplicity = (group.x >> 8) & 0xFF;
      for (uint k = 0; k < n; ++k) {
        uint count = min(kRangeIds, group.y - k * kRangeIds) | multiplicity << 16;
        if (kCompressed) {
          uvec2 chunk = chunks[group.z + k];
          ranges[r + k] = uvec4(chunk.x, chunk.y, count, chunks[group.z + k + 1].x - chunk.x);
        } else {
          ranges[r + k] = uvec4(group.z + k * kRangeIds, 0, count, 0);
        }
      }
    }
    if (node == 0) break;
    childBit = 1u << ((node - 1) % 8);  // Eq. 7.3
    node = (node - 1) / 8;              // Eq. 7.2
  }
  barrier();
  if (t == 0) {
    rangeCount = sharedRangeCount;
    dispatchSize = uvec3(min(sharedRangeCount, pc.maxWorkGroups), 1, 1);
  }
}
