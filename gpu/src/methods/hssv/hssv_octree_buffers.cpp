#include "methods/hssv/hssv_octree_buffers.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>
#include <glm/glm.hpp>

#include "compute_stage.hpp"
#include "sombra/util/check.hpp"
#include "sombra/util/error.hpp"

namespace sombra::gpu {
namespace {

// One LEB128 varint of Octree::idBytes at p; advances p.
uint32_t readVarint(const uint8_t*& p) {
  uint32_t value = 0;
  for (uint32_t shift = 0;; shift += 7) {
    const uint8_t byte = *p++;
    value |= uint32_t(byte & 0x7F) << shift;
    if (!(byte & 0x80)) return value;
  }
}

uint32_t rangesOf(const OctreeGroup& group) { return (group.count + kHssvRangeIds - 1) / kHssvRangeIds; }

uint64_t chunkCount(const Octree& octree) {
  uint64_t n = 0;
  for (const OctreeGroup& group : octree.groups) n += rangesOf(group);
  return n;
}

// uploadStorage() gives an empty table one element.
uint64_t tableBytes(uint64_t elements, uint64_t elementBytes) { return std::max<uint64_t>(elements, 1) * elementBytes; }

}  // namespace

HssvIds parseHssvIds(const std::string& spelling) {
  if (spelling == "compressed") return HssvIds::Compressed;
  if (spelling == "expanded") return HssvIds::Expanded;
  throw InputError("--hssv-ids", fmt::format("'{}' is none of compressed, expanded", spelling));
}

uint64_t hssvOctreeBytes(const Octree& octree, HssvIds encoding) {
  uint64_t bytes = tableBytes(octree.nodeFirstGroup.size(), sizeof(uint32_t)) +
                   tableBytes(octree.groups.size(), sizeof(glm::uvec4));
  if (encoding == HssvIds::Compressed)
    return bytes + tableBytes(chunkCount(octree) + 1, sizeof(glm::uvec2)) +
           tableBytes((octree.idBytes.size() + 3) / 4, sizeof(uint32_t));
  return bytes + tableBytes(0, sizeof(glm::uvec2)) + tableBytes(octree.storedIds(), sizeof(uint32_t));
}

HssvOctreeBuffers::HssvOctreeBuffers(const Context& context, const Octree& octree, HssvIds encoding)
    : encoding(encoding), depth(octree.geometry.depth()) {
  const uint64_t nodeCount = octree.geometry.nodeCount();
  const uint64_t idTotal = octree.storedIds();
  if (idTotal > std::numeric_limits<uint32_t>::max() || octree.groups.size() > std::numeric_limits<uint32_t>::max() ||
      octree.idBytes.size() > std::numeric_limits<uint32_t>::max())
    throw std::runtime_error("method hssv: the octree holds more than 2^32 IDs, groups or ID bytes");
  storedIds = uint32_t(idTotal);

  std::vector<uint32_t> firstGroup(octree.nodeFirstGroup.begin(), octree.nodeFirstGroup.end());
  std::vector<glm::uvec4> groupData(octree.groups.size());
  std::vector<glm::uvec2> chunkData;
  std::vector<uint32_t> idData;
  if (encoding == HssvIds::Expanded) idData.reserve(storedIds);
  const uint8_t* cursor = octree.idBytes.data();
  for (size_t g = 0; g < octree.groups.size(); ++g) {
    const OctreeGroup& group = octree.groups[g];
    // Chunks of consecutive groups are consecutive bytes (the octree's build and cache keep
    // groups in byte order), which lets a chunk's end be the next one's start.
    SOMBRA_CHECK(octree.idBytes.data() + group.byteOffset == cursor);
    const uint32_t first = uint32_t(encoding == HssvIds::Compressed ? chunkData.size() : idData.size());
    groupData[g] = {uint32_t(group.mask) | uint32_t(uint8_t(group.multiplicity)) << 8, group.count, first, 0u};
    uint32_t id = std::numeric_limits<uint32_t>::max();  // the first delta counts from -1
    for (uint32_t k = 0; k < group.count; ++k) {
      if (encoding == HssvIds::Compressed && k % kHssvRangeIds == 0)
        chunkData.push_back({uint32_t(cursor - octree.idBytes.data()), id});
      id += readVarint(cursor) + 1;
      if (encoding == HssvIds::Expanded) idData.push_back(id);
    }
  }

  // Ranges on the path from each node to the root, ignoring masks (an upper bound for any light).
  std::vector<uint32_t> pathRanges(nodeCount, 0);
  for (uint64_t n = 0; n < nodeCount; ++n) {
    uint32_t own = 0;
    for (uint64_t g = octree.nodeFirstGroup[n]; g < octree.nodeFirstGroup[n + 1]; ++g) own += rangesOf(octree.groups[g]);
    pathRanges[n] = own + (n == 0 ? 0 : pathRanges[OctreeGeometry::parent(n)]);
  }
  const auto lowest = pathRanges.begin() + std::ptrdiff_t(OctreeGeometry::levelOffset(depth));
  maxRanges = std::max(1u, *std::max_element(lowest, pathRanges.end()));

  nodeFirstGroup = uploadStorage(context, firstGroup);
  groups = uploadStorage(context, groupData);
  if (encoding == HssvIds::Compressed) {
    chunkData.push_back({uint32_t(cursor - octree.idBytes.data()), 0u});
    std::vector<uint32_t> words((octree.idBytes.size() + 3) / 4, 0u);
    for (size_t i = 0; i < octree.idBytes.size(); ++i) words[i / 4] |= uint32_t(octree.idBytes[i]) << (8 * (i % 4));
    chunks = uploadStorage(context, chunkData);
    ids = uploadStorage(context, words, {}, "hssv octree ID bytes");
  } else {
    chunks = uploadStorage(context, std::vector<glm::uvec2>{});
    ids = uploadStorage(context, idData, {}, "hssv octree IDs");
  }
  SOMBRA_CHECK(bytes() == hssvOctreeBytes(octree, encoding));
}

}  // namespace sombra::gpu
