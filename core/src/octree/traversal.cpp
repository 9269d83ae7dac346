#include "sombra/octree/traversal.hpp"

#include <algorithm>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "ascending_edges.hpp"
#include "sombra/octree/id_blocks.hpp"
#include "traversal_kernels.hpp"

namespace sombra {
namespace {

// Room past the edges for the vector drain's last store (traversal_kernels.hpp).
constexpr size_t kDrainSlack = 16;

struct TreeView {
  const uint64_t* nodeFirstGroup;
  const OctreeGroup* groups;
  const uint8_t* idBytes;
};

// Tests the `count` PE instances whose IDs start at `bytes` (the scalar kernel) and stores their
// multiplicities; returns how many are silhouette. PE planes are scattered over the whole
// InstancePlanes: decode a batch, prefetch its planes, then test, so that the cache misses overlap.
// Results are stored without a branch (a zero multiplicity adds nothing), as about 40% of the PE
// instances are silhouette.
inline uint32_t testPotentialGroup(const uint8_t* bytes, uint32_t count, const InstancePlanes& planes,
                                   const glm::vec4& light, int8_t* const multiplicities) {
  constexpr uint32_t kBatch = 2 * kIdBlock;
  uint32_t batch[kBatch];
  uint32_t id = UINT32_MAX, silhouette = 0;
  for (uint32_t first = 0; first < count; first += kBatch) {
    const uint32_t n = std::min(kBatch, count - first);
    uint32_t k = 0;
    for (uint32_t b = 0; b < n; b += kIdBlock)
      bytes = decodeIdBlock(bytes, std::min(kIdBlock, n - b), id, [&](uint32_t i) { batch[k++] = i; });
    for (k = 0; k < n; ++k) __builtin_prefetch(planes.slots(batch[k]));
    for (k = 0; k < n; ++k) {
      const int m = planes.multiplicity(batch[k], light);
      multiplicities[batch[k]] = static_cast<int8_t>(m);
      silhouette += m != 0;
    }
  }
  return silhouette;
}

// The scalar kernel's one group: an SE group's IDs into the set as they are, a PE group's tested;
// returns how many PE instances are silhouette.
inline uint32_t addGroupScalar(const OctreeGroup& group, const uint8_t* bytes, const InstancePlanes& planes,
                               const glm::vec4& light, int8_t* const multiplicities) {
  if (group.multiplicity == 0) return testPotentialGroup(bytes, group.count, planes, light, multiplicities);
  const int8_t multiplicity = group.multiplicity;
  forEachGroupId(bytes, group.count, [=](uint32_t id) { multiplicities[id] = multiplicity; });
  return 0;
}

// The groups on the path from `lowest` to the root of the tree that apply to the light (the lowest
// node's all do), and their PE and SE ID counts.
void collectPath(const TreeView& tree, uint64_t lowest, std::vector<octree_kernels::PathGroup>& path,
                 TraversalCounts& counts) {
  path.clear();
  counts = {};
  uint64_t node = lowest;
  uint32_t childBit = 0xFF;
  for (;;) {
    const uint64_t lastGroup = tree.nodeFirstGroup[node + 1];
    for (uint64_t g = tree.nodeFirstGroup[node]; g < lastGroup; ++g) {
      const OctreeGroup& group = tree.groups[g];
      if (!(group.mask & childBit)) continue;
      (group.multiplicity == 0 ? counts.potential : counts.silhouette) += group.count;
      path.push_back({tree.idBytes + group.byteOffset, group.count, group.multiplicity});
    }
    if (node == 0) break;
    childBit = 1u << OctreeGeometry::childSlot(node);
    node = OctreeGeometry::parent(node);
  }
}

// From `lowest` to the root of the tree: SE groups go to the set as they are, PE groups are tested.
// Scalar: one group after another as the path is walked. Simd: the path's groups collected first,
// then handed to the vector kernels in one call.
template <bool kSimd>
void traverse(const TreeView& view, uint64_t lowest, const InstancePlanes& planes, const glm::vec4& light,
              int8_t* const multiplicities, TraversalCounts& counts) {
  if constexpr (kSimd) {
    thread_local std::vector<octree_kernels::PathGroup> path;
    collectPath(view, lowest, path, counts);
    counts.potentialSilhouette = octree_kernels::addPathGroups(path.data(), path.size(), planes, light, multiplicities);
    return;
  }
  // Everything the loop reads lives in locals: the set's byte stores may alias any memory, so the
  // compiler would otherwise reload it after each store.
  const TreeView tree = view;
  uint32_t potential = 0, silhouette = 0, potentialSilhouette = 0;
  uint64_t node = lowest;
  uint32_t childBit = 0xFF;  // lowest-level groups all cover the whole cell
  for (;;) {
    const uint64_t lastGroup = tree.nodeFirstGroup[node + 1];
    for (uint64_t g = tree.nodeFirstGroup[node]; g < lastGroup; ++g) {
      const OctreeGroup group = tree.groups[g];
      if (!(group.mask & childBit)) continue;
      (group.multiplicity == 0 ? potential : silhouette) += group.count;
      potentialSilhouette += addGroupScalar(group, tree.idBytes + group.byteOffset, planes, light, multiplicities);
    }
    if (node == 0) break;
    childBit = 1u << OctreeGeometry::childSlot(node);
    node = OctreeGeometry::parent(node);
  }
  counts = {potential, silhouette, potentialSilhouette};
}

// Path groups per task of the threaded traversal: a Conference light's ~1010 groups (~110 IDs
// each) make ~30 tasks, enough to balance them over the cores.
constexpr size_t kThreadedGrain = 32;

// traverse() with the path's groups split among oneTBB tasks (SilhouetteKernel::Threads, the Simd
// kernels). Every instance is in at most one group of the path, so the tasks' multiplicity stores
// never meet; the drain stays on the calling thread.
void traverseThreaded(const TreeView& view, uint64_t lowest, const InstancePlanes& planes, const glm::vec4& light,
                      int8_t* const multiplicities, TraversalCounts& counts) {
  thread_local std::vector<octree_kernels::PathGroup> path;
  collectPath(view, lowest, path, counts);
  const std::vector<octree_kernels::PathGroup>& groups = path;
  counts.potentialSilhouette = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, groups.size(), kThreadedGrain), 0u,
      [&](const tbb::blocked_range<size_t>& r, uint32_t found) {
        return found + octree_kernels::addPathGroups(groups.data() + r.begin(), r.size(), planes, light, multiplicities);
      },
      [](uint32_t a, uint32_t b) { return a + b; });
}

// Instances per window of TraversalOrder::Windows: 16 KB of the set, inside the first-level data
// cache. (Conference, depth 5, SIMD: 4096 instances took 0.94 ms per light, 16384 0.77, 65536 0.71,
// one window 0.68, TraversalOrder::Groups 0.58; docs/history/PERFORMANCE-2026-12.md.)
constexpr uint32_t kWindow = 16384;

// The IDs of one group on the light's path not read yet: the next one (read ahead) and the rest.
struct GroupCursor {
  GroupIdReader rest;
  uint32_t next;
  int8_t multiplicity;
};

// traverse() in TraversalOrder::Windows: PE groups are tested as traverse() does (their plane
// reads, not their stores, are what a batch must overlap); the path's SE groups become cursors,
// and every window of instance IDs takes from each cursor the IDs below its end.
template <bool kSimd>
void traverseByWindow(const TreeView& view, uint64_t lowest, const InstancePlanes& planes, const glm::vec4& light,
                      int8_t* const multiplicities, TraversalCounts& counts) {
  thread_local std::vector<GroupCursor> cursors;
  const TreeView tree = view;
  uint32_t potential = 0, silhouette = 0, potentialSilhouette = 0;
  cursors.clear();
  uint64_t node = lowest;
  uint32_t childBit = 0xFF;
  for (;;) {
    const uint64_t lastGroup = tree.nodeFirstGroup[node + 1];
    for (uint64_t g = tree.nodeFirstGroup[node]; g < lastGroup; ++g) {
      const OctreeGroup group = tree.groups[g];
      if (!(group.mask & childBit) || group.count == 0) continue;
      const uint8_t* bytes = tree.idBytes + group.byteOffset;
      if (group.multiplicity == 0) {
        potential += group.count;
        if constexpr (kSimd) {
          const octree_kernels::PathGroup pe{bytes, group.count, 0};
          potentialSilhouette += octree_kernels::addPathGroups(&pe, 1, planes, light, multiplicities);
        } else {
          potentialSilhouette += testPotentialGroup(bytes, group.count, planes, light, multiplicities);
        }
        continue;
      }
      silhouette += group.count;
      GroupIdReader reader(bytes, group.count);
      const uint32_t first = reader.next();
      cursors.push_back({reader, first, group.multiplicity});
    }
    if (node == 0) break;
    childBit = 1u << OctreeGeometry::childSlot(node);
    node = OctreeGeometry::parent(node);
  }
  GroupCursor* const begin = cursors.data();
  size_t live = cursors.size();
  for (uint64_t end = kWindow; live > 0; end += kWindow) {
    for (size_t c = 0; c < live;) {
      GroupCursor cursor = begin[c];
      bool finished = false;
      while (cursor.next < end) {
        multiplicities[cursor.next] = cursor.multiplicity;
        if (cursor.rest.remaining() == 0) {
          finished = true;
          break;
        }
        cursor.next = cursor.rest.next();
      }
      if (finished) {
        begin[c] = begin[--live];
      } else {
        begin[c] = cursor;
        ++c;
      }
    }
  }
  counts = {potential, silhouette, potentialSilhouette};
}

}  // namespace

OctreeExtractor::OctreeExtractor(const Octree& octree, const EdgeAdjacency& adjacency, SilhouetteKernel kernel,
                                 TraversalOrder order)
    : octree_(octree), adjacency_(adjacency), kernel_(kernel), order_(order), planes_(adjacency) {}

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
  const bool simd = kernel_ != SilhouetteKernel::Scalar;
  const bool windows = order_ == TraversalOrder::Windows;
  int8_t* const multiplicities = edges.multiplicities();
  if (kernel_ == SilhouetteKernel::Threads && !windows)
    traverseThreaded(tree, lowest, planes_, light, multiplicities, local);
  else if (simd && windows)
    traverseByWindow<true>(tree, lowest, planes_, light, multiplicities, local);
  else if (simd)
    traverse<true>(tree, lowest, planes_, light, multiplicities, local);
  else if (windows)
    traverseByWindow<false>(tree, lowest, planes_, light, multiplicities, local);
  else
    traverse<false>(tree, lowest, planes_, light, multiplicities, local);
  out.bitsPerMultiplicity = octree_.bitsPerMultiplicity;
  out.encoded.resize(size_t{local.silhouette} + local.potentialSilhouette + kDrainSlack);
  const size_t count = simd ? octree_kernels::drainAscending(edges, out.encoded.data(), out.bitsPerMultiplicity)
                            : edges.drain(out.encoded.data(), out.bitsPerMultiplicity);
  out.encoded.resize(count);
  if (counts) *counts = local;
}

}  // namespace sombra
