#include "methods/hssv/hssv_octree_buffers.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include <glm/glm.hpp>

#include "compute_stage.hpp"
#include "sombra/octree/id_blocks.hpp"

namespace sombra::gpu {
namespace {

// Appends a group's IDs as blocks of up to kBlockIds (hssv_octree_buffers.hpp).
void appendBlocks(const std::vector<uint32_t>& ids, std::vector<uint32_t>& words) {
  constexpr size_t kBlockIds = 64;
  for (size_t first = 0; first < ids.size(); first += kBlockIds) {
    const size_t n = std::min(kBlockIds, ids.size() - first);
    const uint32_t base = ids[first], span = ids[first + n - 1] - base;
    uint32_t width = 0;
    while (width < 32 && (span >> width) != 0) ++width;
    words.push_back(base);
    words.push_back(width | uint32_t(n) << 8);
    const size_t data = words.size();
    words.resize(data + (n * width + 31) / 32, 0);
    for (size_t k = 0; k < n; ++k) {
      const uint64_t offset = ids[first + k] - base, bit = k * width;
      words[data + bit / 32] |= uint32_t(offset << (bit % 32));
      if (bit % 32 + width > 32) words[data + bit / 32 + 1] |= uint32_t(offset >> (32 - bit % 32));
    }
  }
}

struct TreeRef {
  const std::vector<uint64_t>& nodeFirstGroup;
  const std::vector<OctreeGroup>& groups;
  const std::vector<uint8_t>& idBytes;
  uint32_t depth;
};

std::vector<TreeRef> treesOf(const Octree& octree, bool withOutside) {
  std::vector<TreeRef> trees{{octree.nodeFirstGroup, octree.groups, octree.idBytes, octree.geometry.depth()}};
  if (withOutside && octree.outside.geometry.depth() > 0)
    for (const OutsideFaceTree& face : octree.outside.faces)
      trees.push_back({face.nodeFirstGroup, face.groups, face.idBytes, octree.outside.geometry.depth()});
  return trees;
}

}  // namespace

HssvOctreeBuffers::HssvOctreeBuffers(const Context& context, const Octree& octree, HssvIds encoding, bool withOutside)
    : encoding(encoding) {
  const std::vector<TreeRef> trees = treesOf(octree, withOutside);
  constexpr uint64_t kMax = std::numeric_limits<uint32_t>::max();
  uint64_t allIds = 0, allGroups = 0;
  for (const TreeRef& tree : trees) {
    for (const OctreeGroup& group : tree.groups) allIds += group.count;
    allGroups += tree.groups.size();
  }
  if (allIds > kMax || allGroups >= kMax)
    throw std::runtime_error("method hssv: the octree holds more than 2^32 IDs or groups");
  storedIds = uint32_t(allIds);

  std::vector<uint32_t> firstGroup;
  std::vector<glm::uvec2> groupData;
  groupData.reserve(allGroups + 1);
  std::vector<uint32_t> idData, groupIds;
  if (encoding == HssvIds::Expanded) idData.reserve(storedIds);
  for (const TreeRef& tree : trees) {
    nodeBase.push_back(uint32_t(firstGroup.size()));
    const uint32_t groupBase = uint32_t(groupData.size());
    const uint64_t nodeCount = tree.nodeFirstGroup.size() - 1;
    for (uint64_t n = 0; n < nodeCount; ++n) firstGroup.push_back(groupBase + uint32_t(tree.nodeFirstGroup[n]));
    for (const OctreeGroup& group : tree.groups) {
      if (idData.size() > kMax) throw std::runtime_error("method hssv: the octree's IDs take more than 2^32 words");
      groupData.push_back({uint32_t(group.mask) | uint32_t(uint8_t(group.multiplicity)) << 8, uint32_t(idData.size())});
      groupIds.clear();
      forEachGroupId(tree.idBytes.data() + group.byteOffset, group.count, [&](uint32_t id) { groupIds.push_back(id); });
      if (encoding == HssvIds::Compressed)
        appendBlocks(groupIds, idData);
      else
        idData.insert(idData.end(), groupIds.begin(), groupIds.end());
    }
    // Groups on the path from each node to the root, ignoring masks (an upper bound for any light).
    std::vector<uint32_t> pathGroups(nodeCount, 0);
    for (uint64_t n = 0; n < nodeCount; ++n)
      pathGroups[n] = uint32_t(tree.nodeFirstGroup[n + 1] - tree.nodeFirstGroup[n]) +
                      (n == 0 ? 0 : pathGroups[OctreeGeometry::parent(n)]);
    const auto lowest = pathGroups.begin() + std::ptrdiff_t(OctreeGeometry::levelOffset(tree.depth));
    maxRanges = std::max({maxRanges, 1u, *std::max_element(lowest, pathGroups.end())});
  }
  firstGroup.push_back(uint32_t(groupData.size()));  // the last tree's last node ends here
  if (idData.size() > kMax) throw std::runtime_error("method hssv: the octree's IDs take more than 2^32 words");
  groupData.push_back({0u, uint32_t(idData.size())});

  nodeFirstGroup = uploadStorage(context, firstGroup);
  groups = uploadStorage(context, groupData);
  ids = uploadStorage(context, idData, {},
                      encoding == HssvIds::Compressed ? "hssv octree ID blocks" : "hssv octree IDs");
}

uint64_t HssvOctreeBuffers::idBytes(const Octree& octree, HssvIds encoding, bool withOutside) {
  uint64_t words = 0;
  std::vector<uint32_t> groupIds, blocks;
  for (const TreeRef& tree : treesOf(octree, withOutside))
    for (const OctreeGroup& group : tree.groups) {
      if (encoding == HssvIds::Expanded) {
        words += group.count;
        continue;
      }
      groupIds.clear();
      blocks.clear();
      forEachGroupId(tree.idBytes.data() + group.byteOffset, group.count, [&](uint32_t id) { groupIds.push_back(id); });
      appendBlocks(groupIds, blocks);
      words += blocks.size();
    }
  return words * sizeof(uint32_t);
}

}  // namespace sombra::gpu
