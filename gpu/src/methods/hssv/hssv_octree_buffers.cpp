#include "methods/hssv/hssv_octree_buffers.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include <glm/glm.hpp>

#include "compute_stage.hpp"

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

}  // namespace

HssvOctreeBuffers::HssvOctreeBuffers(const Context& context, const Octree& octree)
    : depth(octree.geometry.depth()) {
  const uint64_t nodeCount = octree.geometry.nodeCount();
  uint64_t idTotal = 0;
  for (const OctreeGroup& group : octree.groups) idTotal += group.count;
  if (idTotal > std::numeric_limits<uint32_t>::max() || octree.groups.size() > std::numeric_limits<uint32_t>::max())
    throw std::runtime_error("method hssv: the octree holds more than 2^32 IDs or groups");
  storedIds = uint32_t(idTotal);

  std::vector<uint32_t> firstGroup(octree.nodeFirstGroup.begin(), octree.nodeFirstGroup.end());
  std::vector<glm::uvec4> groupData(octree.groups.size());
  std::vector<uint32_t> idData;
  idData.reserve(storedIds);
  for (size_t g = 0; g < octree.groups.size(); ++g) {
    const OctreeGroup& group = octree.groups[g];
    groupData[g] = {uint32_t(group.mask) | uint32_t(uint8_t(group.multiplicity)) << 8, group.count,
                    uint32_t(idData.size()), 0u};
    const uint8_t* bytes = octree.idBytes.data() + group.byteOffset;
    uint32_t id = std::numeric_limits<uint32_t>::max();  // the first delta counts from -1
    for (uint32_t k = 0; k < group.count; ++k) {
      id += readVarint(bytes) + 1;
      idData.push_back(id);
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
  ids = uploadStorage(context, idData);
}

}  // namespace sombra::gpu
