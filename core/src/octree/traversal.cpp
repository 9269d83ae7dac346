#include "sombra/octree/traversal.hpp"

#include <algorithm>

#include "ascending_edges.hpp"
#include "varint.hpp"

namespace sombra {

OctreeExtractor::OctreeExtractor(const Octree& octree, const EdgeAdjacency& adjacency)
    : octree_(octree), adjacency_(adjacency), planes_(adjacency) {}

bool OctreeExtractor::covers(const glm::vec4& light) const {
  return light.w == 1.0f && octree_.geometry.lowestVoxel(glm::vec3(light)).has_value();
}

Silhouette OctreeExtractor::extract(const glm::vec4& light, TraversalCounts* counts) const {
  const std::optional<uint64_t> lowest =
      light.w == 1.0f ? octree_.geometry.lowestVoxel(glm::vec3(light)) : std::nullopt;
  if (!lowest) return extractSilhouette(adjacency_, light, MultiplicityAlgorithm::ReferenceEdge);

  thread_local AscendingEdges edges;
  if (edges.capacity() != octree_.instanceCount) edges.reset(octree_.instanceCount);
  const AscendingEdges::Writer writer = edges.writer();
  TraversalCounts local;
  uint64_t node = *lowest;
  uint32_t childBit = 0xFF;  // lowest-level groups all cover the whole voxel
  for (;;) {
    for (uint64_t g = octree_.nodeFirstGroup[node]; g < octree_.nodeFirstGroup[node + 1]; ++g) {
      const OctreeGroup& group = octree_.groups[g];
      if (!(group.mask & childBit)) continue;
      const uint8_t* bytes = octree_.idBytes.data() + group.byteOffset;
      uint32_t id = UINT32_MAX;
      if (group.multiplicity != 0) {
        local.silhouette += group.count;
        for (uint32_t k = 0; k < group.count; ++k) {
          id += varint::readAhead(bytes) + 1;
          writer.add(id, group.multiplicity);
        }
      } else {
        local.potential += group.count;
        // PE planes are scattered over the whole InstancePlanes: decode a batch, prefetch its
        // planes, then test, so that the cache misses overlap.
        constexpr uint32_t kBatch = 32;
        uint32_t batch[kBatch];
        for (uint32_t first = 0; first < group.count; first += kBatch) {
          const uint32_t n = std::min(kBatch, group.count - first);
          for (uint32_t k = 0; k < n; ++k) {
            id += varint::readAhead(bytes) + 1;
            batch[k] = id;
            __builtin_prefetch(planes_.slots(id));
          }
          for (uint32_t k = 0; k < n; ++k) {
            const int m = planes_.multiplicity(batch[k], light);
            if (m != 0) {
              writer.add(batch[k], m);
              ++local.potentialSilhouette;
            }
          }
        }
      }
    }
    if (node == 0) break;
    childBit = 1u << OctreeGeometry::childSlot(node);
    node = OctreeGeometry::parent(node);
  }
  Silhouette result;
  result.bitsPerMultiplicity = octree_.bitsPerMultiplicity;
  result.encoded.reserve(local.silhouette + local.potentialSilhouette);
  edges.drain(result.encoded, result.bitsPerMultiplicity);
  if (counts) *counts = local;
  return result;
}

}  // namespace sombra
