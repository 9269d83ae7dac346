#include "sombra/octree/build.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <stdexcept>

#include <unistd.h>

#include <fmt/core.h>
#include <spdlog/spdlog.h>
#include <tbb/parallel_for.h>

#include "sombra/octree/id_blocks.hpp"
#include "sombra/octree/instance_planes.hpp"
#include "sombra/octree/outside_cell_test.hpp"
#include "sombra/octree/voxel_test.hpp"
#include "sombra/silhouette/encoding.hpp"
#include "sombra/util/progress.hpp"

namespace sombra {
namespace {

static_assert(kIdBytesPadding >= kIdReadAhead, "a tree's IDs decode within its bytes");

// A set of a node under construction: child mask and multiplicity (0: PE), ordered for a
// deterministic file.
using SetKey = uint16_t;
SetKey makeKey(uint8_t mask, int multiplicity) {
  return static_cast<SetKey>(mask | (static_cast<uint16_t>(static_cast<uint8_t>(multiplicity)) << 8));
}
uint8_t keyMask(SetKey key) { return static_cast<uint8_t>(key & 0xFF); }
int8_t keyMultiplicity(SetKey key) { return static_cast<int8_t>(key >> 8); }

using NodeSets = std::map<SetKey, std::vector<uint32_t>>;

// Without -mpopcnt std::popcount is a library call; masks have 8 bits.
uint32_t popcount8(uint32_t mask) {
  mask = mask - ((mask >> 1) & 0x55u);
  mask = (mask & 0x33u) + ((mask >> 2) & 0x33u);
  return (mask + (mask >> 4)) & 0x0Fu;
}

void moveInto(std::vector<uint32_t>& target, std::vector<uint32_t>& ids) {
  if (target.empty())
    target.swap(ids);
  else
    target.insert(target.end(), ids.begin(), ids.end());
}

// PE instances handed to a node, with copies of their slot planes so that classifying them
// streams through memory instead of gathering from the whole InstancePlanes.
struct PotentialList {
  std::vector<uint32_t> ids;
  std::vector<glm::vec4> planes;  // slotCount per ID
};

struct CompactNode {
  std::vector<OctreeGroup> groups;  // byteOffset relative to bytes
  std::vector<uint8_t> bytes;
};

// The octree's cells: voxels, each classified for its box grown by the margin.
class VoxelCells {
 public:
  explicit VoxelCells(const OctreeGeometry& geometry) : geometry_(geometry) {}
  uint32_t depth() const { return geometry_.depth(); }
  uint64_t nodeCount() const { return geometry_.nodeCount(); }
  int8_t classifyRoot(const glm::vec4* slots, uint32_t slotCount) const {
    VoxelBox root = geometry_.box(0);
    root.half += geometry_.margin();
    return classifyInstance(slots, slotCount, root);
  }
  auto children(uint64_t node) const {
    return [box = geometry_.box(node), margin = geometry_.margin()](const glm::vec4* slots, uint32_t slotCount) {
      return classifyChildren(slots, slotCount, box, margin);
    };
  }

 private:
  const OctreeGeometry& geometry_;
};

// One face tree of the outside hierarchy, each cell classified for its grown region.
class OutsideCells {
 public:
  OutsideCells(const OutsideGeometry& geometry, uint32_t face) : geometry_(geometry), face_(face) {}
  uint32_t depth() const { return geometry_.depth(); }
  uint64_t nodeCount() const { return geometry_.nodeCount(); }
  int8_t classifyRoot(const glm::vec4* slots, uint32_t slotCount) const {
    return classifyInstance(slots, slotCount, geometry_, geometry_.region(face_, 0));
  }
  auto children(uint64_t node) const {
    std::array<OutsideRegion, 8> regions;
    for (uint32_t k = 0; k < 8; ++k) regions[k] = geometry_.region(face_, OctreeGeometry::child(node, k));
    return [regions, &geometry = geometry_](const glm::vec4* slots, uint32_t slotCount) {
      std::array<int8_t, 8> classes;
      for (uint32_t k = 0; k < 8; ++k) classes[k] = classifyInstance(slots, slotCount, geometry, regions[k]);
      return classes;
    };
  }

 private:
  const OutsideGeometry& geometry_;
  const uint32_t face_;
};

// The groups of one complete 8-ary tree of cells (octree.hpp), Cells: VoxelCells or OutsideCells.
struct GroupTree {
  std::vector<uint64_t>& nodeFirstGroup;
  std::vector<OctreeGroup>& groups;
  std::vector<uint8_t>& idBytes;
};

template <class Cells>
class Builder {
 public:
  Builder(const InstancePlanes& planes, const Cells& cells, const OctreeParameters& parameters, Progress& progress)
      : planes_(planes),
        cells_(cells),
        parameters_(parameters),
        minShared_(parameters.compression == OctreeCompression::Bitmask8 ? 2 : 8),
        progress_(progress),
        sets_(cells.nodeCount()),
        compact_(cells.nodeCount()) {}

  void build(GroupTree tree) {
    PotentialList potential;
    for (uint32_t id = 0; id < planes_.instanceCount(); ++id) {
      const int8_t m = cells_.classifyRoot(planes_.slots(id), planes_.slotCount());
      if (m == kPotential)
        append(potential, id, planes_.slots(id));
      else if (m != 0)
        sets_[0][makeKey(0xFF, m)].push_back(id);
    }
    processNode(0, 0, std::move(potential));
    compress(0);
    assemble(tree);
  }

 private:
  void append(PotentialList& list, uint32_t id, const glm::vec4* slots) const {
    list.ids.push_back(id);
    list.planes.insert(list.planes.end(), slots, slots + planes_.slotCount());
  }

  void processNode(uint64_t node, uint32_t level, PotentialList potential) {
    const bool childrenAreLowest = level + 1 == cells_.depth();
    const auto classifyChildren = cells_.children(node);
    const int maxMultiplicity = static_cast<int>(planes_.slotCount());
    const uint32_t width = 2 * planes_.slotCount() + 1;  // multiplicities -slots..slots
    // Flat sets for the loop below, moved into the node maps after it: [mask][m] and [child][m].
    std::vector<std::vector<uint32_t>> own(256 * width), childFull(8 * width);
    std::array<PotentialList, 8> childPotential;
    if (!childrenAreLowest)
      for (auto& list : childPotential) {
        list.ids.reserve(potential.ids.size());
        list.planes.reserve(potential.planes.size());
      }
    for (size_t i = 0; i < potential.ids.size(); ++i) {
      const uint32_t id = potential.ids[i];
      const glm::vec4* slots = potential.planes.data() + i * planes_.slotCount();
      const std::array<int8_t, 8> classes = classifyChildren(slots, planes_.slotCount());
      uint32_t grouped = 0;
      for (uint32_t k = 0; k < 8; ++k) {
        if (grouped & (1u << k)) continue;
        uint32_t mask = 0;
        for (uint32_t j = k; j < 8; ++j)
          if (classes[j] == classes[k]) mask |= 1u << j;
        grouped |= mask;
        const int8_t value = classes[k];
        if (value == 0) continue;
        if (value == kPotential && !childrenAreLowest) {
          for (uint32_t j = 0; j < 8; ++j)
            if (mask & (1u << j)) append(childPotential[j], id, slots);
          continue;
        }
        const uint32_t m = static_cast<uint32_t>((value == kPotential ? 0 : value) + maxMultiplicity);
        if (popcount8(mask) >= minShared_) {
          own[mask * width + m].push_back(id);
        } else {
          for (uint32_t j = 0; j < 8; ++j)
            if (mask & (1u << j)) childFull[j * width + m].push_back(id);
        }
      }
    }
    for (uint32_t i = 0; i < own.size(); ++i)
      if (!own[i].empty())
        moveInto(sets_[node][makeKey(static_cast<uint8_t>(i / width), static_cast<int>(i % width) - maxMultiplicity)], own[i]);
    for (uint32_t i = 0; i < childFull.size(); ++i)
      if (!childFull[i].empty())
        moveInto(sets_[OctreeGeometry::child(node, i / width)][makeKey(0xFF, static_cast<int>(i % width) - maxMultiplicity)],
                 childFull[i]);
    potential = {};
    progress_.advance();
    if (!childrenAreLowest)
      tbb::parallel_for(0u, 8u, [&](uint32_t j) {
        processNode(OctreeGeometry::child(node, j), level + 1, std::move(childPotential[j]));
      });
    pullUp(node);
    if (parameters_.smallGroupThreshold > 0) pushDown(node);
    for (uint32_t j = 0; j < 8; ++j) compress(OctreeGeometry::child(node, j));
  }

  // Second pass: IDs that enough children hold for their whole box move up under those children's mask.
  void pullUp(uint64_t node) {
    std::vector<uint64_t> entries;  // multiplicity byte << 40 | id << 3 | child slot
    for (uint32_t j = 0; j < 8; ++j) {
      NodeSets& child = sets_[OctreeGeometry::child(node, j)];
      for (auto it = child.begin(); it != child.end();) {
        if (keyMask(it->first) != 0xFF) {
          ++it;
          continue;
        }
        const uint64_t m = static_cast<uint8_t>(keyMultiplicity(it->first));
        for (const uint32_t id : it->second) entries.push_back(m << 40 | uint64_t{id} << 3 | j);
        it = child.erase(it);
      }
    }
    std::sort(entries.begin(), entries.end());
    NodeSets& own = sets_[node];
    for (size_t first = 0; first < entries.size();) {
      size_t last = first;
      uint32_t mask = 0;
      while (last < entries.size() && (entries[last] >> 3) == (entries[first] >> 3)) mask |= 1u << (entries[last++] & 7);
      const uint32_t id = static_cast<uint32_t>((entries[first] >> 3) & 0xFFFFFFFFu);
      const int m = static_cast<int8_t>(entries[first] >> 40);
      if (popcount8(mask) >= minShared_) {
        own[makeKey(static_cast<uint8_t>(mask), m)].push_back(id);
      } else {
        for (size_t e = first; e < last; ++e)
          sets_[OctreeGeometry::child(node, entries[e] & 7)][makeKey(0xFF, m)].push_back(id);
      }
      first = last;
    }
  }

  // Third pass: small partial-mask groups move down into the children they cover.
  void pushDown(uint64_t node) {
    NodeSets& own = sets_[node];
    for (auto it = own.begin(); it != own.end();) {
      const uint8_t mask = keyMask(it->first);
      if (mask == 0xFF || it->second.size() >= parameters_.smallGroupThreshold) {
        ++it;
        continue;
      }
      for (uint32_t j = 0; j < 8; ++j) {
        if (!(mask & (1u << j))) continue;
        std::vector<uint32_t>& target = sets_[OctreeGeometry::child(node, j)][makeKey(0xFF, keyMultiplicity(it->first))];
        target.insert(target.end(), it->second.begin(), it->second.end());
      }
      it = own.erase(it);
    }
  }

  void compress(uint64_t node) {
    CompactNode& out = compact_[node];
    for (auto& [key, ids] : sets_[node]) {
      if (ids.empty()) continue;
      std::sort(ids.begin(), ids.end());
      out.groups.push_back({keyMask(key), keyMultiplicity(key), 0, static_cast<uint32_t>(ids.size()), out.bytes.size()});
      appendIdBlocks(ids, out.bytes);
    }
    NodeSets().swap(sets_[node]);
  }

  void assemble(GroupTree tree) {
    tree.nodeFirstGroup.assign(compact_.size() + 1, 0);
    uint64_t groupCount = 0, byteCount = 0;
    for (size_t n = 0; n < compact_.size(); ++n) {
      tree.nodeFirstGroup[n] = groupCount;
      groupCount += compact_[n].groups.size();
      byteCount += compact_[n].bytes.size();
    }
    tree.nodeFirstGroup.back() = groupCount;
    tree.groups.reserve(groupCount);
    tree.idBytes.reserve(byteCount + kIdBytesPadding);
    for (CompactNode& node : compact_) {
      for (OctreeGroup g : node.groups) {
        g.byteOffset += tree.idBytes.size();
        tree.groups.push_back(g);
      }
      tree.idBytes.insert(tree.idBytes.end(), node.bytes.begin(), node.bytes.end());
      CompactNode().groups.swap(node.groups);
      std::vector<uint8_t>().swap(node.bytes);
    }
    tree.idBytes.resize(tree.idBytes.size() + kIdBytesPadding, 0);
  }

  const InstancePlanes& planes_;
  const Cells& cells_;
  const OctreeParameters& parameters_;
  const uint32_t minShared_;
  Progress& progress_;
  std::vector<NodeSets> sets_;
  std::vector<CompactNode> compact_;
};

OutsideHierarchy buildOutside(const InstancePlanes& planes, const OctreeGeometry& root,
                              const OctreeParameters& parameters, bool quiet) {
  OutsideHierarchy outside;
  outside.geometry = OutsideGeometry(root.rootMin(), root.rootMax(), parameters.outsideDepth, parameters.outsideFar);
  Progress progress("outside build", 6 * OctreeGeometry::levelOffset(parameters.outsideDepth), !quiet);
  for (uint32_t face = 0; face < 6; ++face) {
    OutsideFaceTree& tree = outside.faces[face];
    Builder(planes, OutsideCells(outside.geometry, face), parameters, progress)
        .build({tree.nodeFirstGroup, tree.groups, tree.idBytes});
  }
  progress.finish();
  return outside;
}

}  // namespace

OutsideHierarchy buildOutsideHierarchy(const EdgeAdjacency& adjacency, const OctreeGeometry& root,
                                       const OctreeParameters& parameters) {
  validate(parameters);
  if (parameters.outsideDepth == 0) throw std::invalid_argument("outside hierarchy: outside depth is 0");
  return buildOutside(InstancePlanes(adjacency), root, parameters, false);
}

uint64_t estimateOctreeBytes(uint32_t edgeCount, const OctreeParameters& parameters) {
  constexpr std::array<double, kMaxOctreeDepth + 1> kVoxelMegabytes = {5.0, 2.86, 1.63, 0.93, 0.53, 0.30, 0.17};
  const double compression = parameters.compression == OctreeCompression::Bitmask8 ? 0.32 * (1.0 - 0.2114) : 1.0;
  const uint32_t depth = std::min(parameters.depth, kMaxOctreeDepth);
  const double megabytes = edgeCount / 1e6 * static_cast<double>(uint64_t{1} << (3 * depth)) *
                           kVoxelMegabytes[depth] * compression;
  return static_cast<uint64_t>(megabytes * 1024.0 * 1024.0);
}

uint64_t defaultOctreeBudget() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || pageSize <= 0) return uint64_t{4} << 30;
  return static_cast<uint64_t>(pages) * static_cast<uint64_t>(pageSize) / 2;
}

Octree buildOctree(const EdgeAdjacency& adjacency, const Bounds& sceneBounds, const OctreeParameters& parameters,
                   const OctreeBuildOptions& options) {
  validate(parameters);
  if (sceneBounds.empty()) throw std::invalid_argument("octree: the scene has no bounds");
  const uint64_t estimate = estimateOctreeBytes(adjacency.edgeCount(), parameters);
  const uint64_t budget = options.budgetBytes ? options.budgetBytes : defaultOctreeBudget();
  if (!options.quiet)
    spdlog::info("octree: depth {}, scale {}, {} edges: estimated size {:.1f} MB (Eq. 7.4), budget {:.1f} MB",
                 parameters.depth, parameters.scale, adjacency.edgeCount(), estimate / 1048576.0, budget / 1048576.0);
  if (estimate > budget)
    throw std::runtime_error(fmt::format(
        "octree of depth {} for {} edges is estimated at {:.1f} MB (Eq. 7.4, {} bytes), over the budget of {} bytes; "
        "lower --octree-depth or raise --octree-budget",
        parameters.depth, adjacency.edgeCount(), estimate / 1048576.0, estimate, budget));

  InstancePlanes planes(adjacency);
  if (planes.slotCount() > 127) throw std::length_error("octree: an edge instance has more than 127 opposite vertices");
  const uint32_t bpm = bitsPerMultiplicity(adjacency.maxOppositeVertices);
  if (planes.instanceCount() > 0 && (uint64_t{planes.instanceCount() - 1} << bpm) > UINT32_MAX)
    throw std::length_error("octree: edge instance IDs do not fit the 32-bit encoding of Alg. 14");

  Octree octree;
  octree.parameters = parameters;
  octree.geometry = OctreeGeometry(sceneBounds, parameters.depth, parameters.scale);
  octree.instanceCount = planes.instanceCount();
  octree.bitsPerMultiplicity = bpm;
  Progress progress("octree build", OctreeGeometry::levelOffset(parameters.depth), !options.quiet);
  Builder(planes, VoxelCells(octree.geometry), parameters, progress)
      .build({octree.nodeFirstGroup, octree.groups, octree.idBytes});
  progress.finish();
  if (parameters.outsideDepth > 0) octree.outside = buildOutside(planes, octree.geometry, parameters, options.quiet);
  return octree;
}

}  // namespace sombra
