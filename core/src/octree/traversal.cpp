#include "sombra/octree/traversal.hpp"

#include <algorithm>
#include <atomic>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "ascending_edges.hpp"
#include "traversal_kernels.hpp"
#include "varint.hpp"

namespace sombra {
namespace {

// Room past the edges for the vector drain's last store (traversal_kernels.hpp).
constexpr size_t kDrainSlack = 16;

struct TreeView {
  const uint64_t* nodeFirstGroup;
  const OctreeGroup* groups;
  const uint8_t* idBytes;
};

// Marks the chunk of instance `id` dirty. Tasks of the threaded traversal (kShared) store to
// distinct multiplicity bytes but may share a chunk's dirty byte: a relaxed atomic store of the same
// value, a plain byte store on x86.
template <bool kShared>
inline void markDirty(uint8_t* const dirty, uint32_t id) {
  if constexpr (kShared)
    std::atomic_ref<uint8_t>(dirty[id / AscendingEdges::kChunk]).store(1, std::memory_order_relaxed);
  else
    dirty[id / AscendingEdges::kChunk] = 1;
}

// Tests the `count` PE instances whose IDs start at `bytes` and stores their multiplicities;
// returns how many are silhouette. PE planes are scattered over the whole InstancePlanes: decode
// a batch, prefetch its planes, then test, so that the cache misses overlap. Results are stored
// without a branch (a zero multiplicity adds nothing), as about 40% of the PE instances are
// silhouette.
template <bool kSimd, bool kShared = false>
inline uint32_t testPotentialGroup(const uint8_t* bytes, uint32_t count, const InstancePlanes& planes,
                                   const glm::vec4& light, int8_t* const multiplicities, uint8_t* const dirty) {
  constexpr uint32_t kBatch = octree_kernels::kMaxPotentialBatch;
  uint32_t batch[kBatch];
  int32_t m[kBatch];
  uint32_t id = UINT32_MAX, silhouette = 0;
  for (uint32_t first = 0; first < count; first += kBatch) {
    const uint32_t n = std::min(kBatch, count - first);
    for (uint32_t k = 0; k < n; ++k) {
      id += varint::readAhead(bytes) + 1;
      batch[k] = id;
      __builtin_prefetch(planes.slots(id));
    }
    if constexpr (kSimd) {
      for (uint32_t k = n; k < kBatch; ++k) batch[k] = id;  // valid instances for the vector tail
      octree_kernels::potentialMultiplicities(planes, batch, n, light, m);
    } else {
      for (uint32_t k = 0; k < n; ++k) m[k] = planes.multiplicity(batch[k], light);
    }
    for (uint32_t k = 0; k < n; ++k) {
      multiplicities[batch[k]] = static_cast<int8_t>(m[k]);
      markDirty<kShared>(dirty, batch[k]);
      silhouette += m[k] != 0;
    }
  }
  return silhouette;
}

// One group's IDs into the set: an SE group's as they are, a PE group's tested (kSimd: a vector
// of instances at a time); returns how many PE instances are silhouette.
template <bool kSimd, bool kShared>
inline uint32_t addGroup(const OctreeGroup& group, const uint8_t* bytes, const InstancePlanes& planes,
                         const glm::vec4& light, int8_t* const multiplicities, uint8_t* const dirty) {
  if (group.multiplicity == 0)
    return testPotentialGroup<kSimd, kShared>(bytes, group.count, planes, light, multiplicities, dirty);
  uint32_t id = UINT32_MAX;
  for (uint32_t k = 0; k < group.count; ++k) {
    id += varint::readAhead(bytes) + 1;
    multiplicities[id] = group.multiplicity;
    markDirty<kShared>(dirty, id);
  }
  return 0;
}

// From `lowest` to the root of the tree: SE groups go to the set as they are, PE groups are tested
// (kSimd: a vector of instances at a time). Everything the loops read lives in locals: the set's
// byte stores may alias any memory, so the compiler would otherwise reload it after each store.
template <bool kSimd>
void traverse(const TreeView& view, uint64_t lowest, const InstancePlanes& planes, const glm::vec4& light,
              const AscendingEdges::Writer writer, TraversalCounts& counts) {
  const TreeView tree = view;
  int8_t* const multiplicities = writer.multiplicities;
  uint8_t* const dirty = writer.dirty;
  uint32_t potential = 0, silhouette = 0, potentialSilhouette = 0;
  uint64_t node = lowest;
  uint32_t childBit = 0xFF;  // lowest-level groups all cover the whole cell
  for (;;) {
    const uint64_t lastGroup = tree.nodeFirstGroup[node + 1];
    for (uint64_t g = tree.nodeFirstGroup[node]; g < lastGroup; ++g) {
      const OctreeGroup group = tree.groups[g];
      if (!(group.mask & childBit)) continue;
      (group.multiplicity == 0 ? potential : silhouette) += group.count;
      potentialSilhouette +=
          addGroup<kSimd, false>(group, tree.idBytes + group.byteOffset, planes, light, multiplicities, dirty);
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
// PE tests). Every instance is in at most one group of the path, so the tasks' multiplicity
// stores never meet; the drain stays on the calling thread.
void traverseThreaded(const TreeView& view, uint64_t lowest, const InstancePlanes& planes, const glm::vec4& light,
                      const AscendingEdges::Writer writer, TraversalCounts& counts) {
  thread_local std::vector<const OctreeGroup*> path;
  path.clear();
  uint32_t potential = 0, silhouette = 0;
  uint64_t node = lowest;
  uint32_t childBit = 0xFF;
  for (;;) {
    for (uint64_t g = view.nodeFirstGroup[node]; g < view.nodeFirstGroup[node + 1]; ++g) {
      const OctreeGroup& group = view.groups[g];
      if (!(group.mask & childBit)) continue;
      (group.multiplicity == 0 ? potential : silhouette) += group.count;
      path.push_back(&group);
    }
    if (node == 0) break;
    childBit = 1u << OctreeGeometry::childSlot(node);
    node = OctreeGeometry::parent(node);
  }
  const std::vector<const OctreeGroup*>& groups = path;
  const uint32_t potentialSilhouette = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, groups.size(), kThreadedGrain), 0u,
      [&](const tbb::blocked_range<size_t>& r, uint32_t found) {
        for (size_t i = r.begin(); i < r.end(); ++i)
          found += addGroup<true, true>(*groups[i], view.idBytes + groups[i]->byteOffset, planes, light,
                                        writer.multiplicities, writer.dirty);
        return found;
      },
      [](uint32_t a, uint32_t b) { return a + b; });
  counts = {potential, silhouette, potentialSilhouette};
}

// Instances per window of TraversalOrder::Windows: 16 KB of the set, inside the first-level data
// cache. (Conference, depth 5, SIMD: 4096 instances took 0.94 ms per light, 16384 0.77, 65536 0.71,
// one window 0.68, TraversalOrder::Groups 0.58; docs/history/PERFORMANCE-2026-12.md.)
constexpr uint32_t kWindow = 16384;

// The IDs of one group on the light's path not read yet: the next one (decoded ahead), how many
// remain counting it, and where the rest are.
struct GroupCursor {
  const uint8_t* bytes;
  uint32_t next;
  uint32_t remaining;
  int8_t multiplicity;  // 0: potential
};

// traverse() in TraversalOrder::Windows: PE groups are tested as traverse() does (their plane
// reads, not their stores, are what a batch must overlap); the path's SE groups become cursors,
// and every window of instance IDs takes from each cursor the IDs below its end.
template <bool kSimd>
void traverseByWindow(const TreeView& view, uint64_t lowest, const InstancePlanes& planes, const glm::vec4& light,
                      const AscendingEdges::Writer writer, TraversalCounts& counts) {
  thread_local std::vector<GroupCursor> cursors;
  const TreeView tree = view;
  int8_t* const multiplicities = writer.multiplicities;
  uint8_t* const dirty = writer.dirty;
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
        potentialSilhouette += testPotentialGroup<kSimd>(bytes, group.count, planes, light, multiplicities, dirty);
        continue;
      }
      silhouette += group.count;
      const uint32_t first = varint::readAhead(bytes);
      cursors.push_back({bytes, first, group.count, group.multiplicity});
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
      while (cursor.next < end) {
        multiplicities[cursor.next] = cursor.multiplicity;
        dirty[cursor.next / AscendingEdges::kChunk] = 1;
        if (--cursor.remaining == 0) break;
        cursor.next += varint::readAhead(cursor.bytes) + 1;
      }
      if (cursor.remaining == 0) {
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
  if (kernel_ == SilhouetteKernel::Threads && !windows)
    traverseThreaded(tree, lowest, planes_, light, edges.writer(), local);
  else if (simd && windows)
    traverseByWindow<true>(tree, lowest, planes_, light, edges.writer(), local);
  else if (simd)
    traverse<true>(tree, lowest, planes_, light, edges.writer(), local);
  else if (windows)
    traverseByWindow<false>(tree, lowest, planes_, light, edges.writer(), local);
  else
    traverse<false>(tree, lowest, planes_, light, edges.writer(), local);
  out.bitsPerMultiplicity = octree_.bitsPerMultiplicity;
  out.encoded.resize(size_t{local.silhouette} + local.potentialSilhouette + kDrainSlack);
  const size_t count = simd ? octree_kernels::drainAscending(edges, out.encoded.data(), out.bitsPerMultiplicity)
                            : edges.drain(out.encoded.data(), out.bitsPerMultiplicity);
  out.encoded.resize(count);
  if (counts) *counts = local;
}

}  // namespace sombra
