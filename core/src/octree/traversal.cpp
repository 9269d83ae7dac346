#include "sombra/octree/traversal.hpp"

#include <algorithm>

#include "ascending_edges.hpp"
#include "varint.hpp"

namespace sombra {
namespace {

struct TreeView {
  const uint64_t* nodeFirstGroup;
  const OctreeGroup* groups;
  const uint8_t* idBytes;
};

// From `lowest` to the root of the tree: SE groups go to the set as they are, PE groups are tested.
void traverse(const TreeView& tree, uint64_t lowest, const InstancePlanes& planes, const glm::vec4& light,
              const AscendingEdges::Writer& writer, TraversalCounts& counts) {
  uint64_t node = lowest;
  uint32_t childBit = 0xFF;  // lowest-level groups all cover the whole cell
  for (;;) {
    for (uint64_t g = tree.nodeFirstGroup[node]; g < tree.nodeFirstGroup[node + 1]; ++g) {
      const OctreeGroup& group = tree.groups[g];
      if (!(group.mask & childBit)) continue;
      const uint8_t* bytes = tree.idBytes + group.byteOffset;
      uint32_t id = UINT32_MAX;
      if (group.multiplicity != 0) {
        counts.silhouette += group.count;
        for (uint32_t k = 0; k < group.count; ++k) {
          id += varint::readAhead(bytes) + 1;
          writer.add(id, group.multiplicity);
        }
        continue;
      }
      counts.potential += group.count;
      // PE planes are scattered over the whole InstancePlanes: decode a batch, prefetch its
      // planes, then test, so that the cache misses overlap.
      constexpr uint32_t kBatch = 32;
      uint32_t batch[kBatch];
      for (uint32_t first = 0; first < group.count; first += kBatch) {
        const uint32_t n = std::min(kBatch, group.count - first);
        for (uint32_t k = 0; k < n; ++k) {
          id += varint::readAhead(bytes) + 1;
          batch[k] = id;
          __builtin_prefetch(planes.slots(id));
        }
        for (uint32_t k = 0; k < n; ++k) {
          const int m = planes.multiplicity(batch[k], light);
          if (m != 0) {
            writer.add(batch[k], m);
            ++counts.potentialSilhouette;
          }
        }
      }
    }
    if (node == 0) break;
    childBit = 1u << OctreeGeometry::childSlot(node);
    node = OctreeGeometry::parent(node);
  }
}

}  // namespace

OctreeExtractor::OctreeExtractor(const Octree& octree, const EdgeAdjacency& adjacency)
    : octree_(octree), adjacency_(adjacency), planes_(adjacency) {}

bool OctreeExtractor::covers(const glm::vec4& light) const {
  return light.w == 1.0f && octree_.geometry.lowestVoxel(glm::vec3(light)).has_value();
}

bool OctreeExtractor::coversOutside(const glm::vec4& light) const {
  return octree_.outside.geometry.cell(light).has_value();
}

Silhouette OctreeExtractor::extract(const glm::vec4& light, TraversalCounts* counts) const {
  Silhouette result;
  extract(light, result, counts);
  return result;
}

void OctreeExtractor::extract(const glm::vec4& light, Silhouette& out, TraversalCounts* counts) const {
  TreeView tree{};
  uint64_t lowest = 0;
  if (const std::optional<uint64_t> voxel =
          light.w == 1.0f ? octree_.geometry.lowestVoxel(glm::vec3(light)) : std::nullopt) {
    tree = {octree_.nodeFirstGroup.data(), octree_.groups.data(), octree_.idBytes.data()};
    lowest = *voxel;
  } else if (const std::optional<OutsideCell> cell = octree_.outside.geometry.cell(light)) {
    const OutsideFaceTree& face = octree_.outside.faces[cell->face];
    tree = {face.nodeFirstGroup.data(), face.groups.data(), face.idBytes.data()};
    lowest = cell->node;
  } else {
    out = extractSilhouette(adjacency_, light, MultiplicityAlgorithm::ReferenceEdge);
    if (counts) *counts = {};
    return;
  }
  thread_local AscendingEdges edges;
  if (edges.capacity() != octree_.instanceCount) edges.reset(octree_.instanceCount);
  TraversalCounts local;
  traverse(tree, lowest, planes_, light, edges.writer(), local);
  out.bitsPerMultiplicity = octree_.bitsPerMultiplicity;
  out.encoded.resize(local.silhouette + local.potentialSilhouette);
  edges.drain(out.encoded.data(), out.bitsPerMultiplicity);
  if (counts) *counts = local;
}

}  // namespace sombra
