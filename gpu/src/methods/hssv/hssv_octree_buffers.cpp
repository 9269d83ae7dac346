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

// Appends nibble varints to uints, eight nibbles each, the first in the low bits.
class NibbleWriter {
 public:
  void append(uint32_t delta) {
    for (;;) {
      const uint32_t more = delta >= 8 ? 8u : 0u;
      put((delta & 7) | more);
      delta >>= 3;
      if (!more) return;
    }
  }
  uint64_t nibbles() const { return nibbles_; }
  const std::vector<uint32_t>& words() const { return words_; }

 private:
  void put(uint32_t nibble) {
    if (nibbles_ % 8 == 0) words_.push_back(0);
    words_.back() |= nibble << (4 * (nibbles_ % 8));
    ++nibbles_;
  }

  std::vector<uint32_t> words_;
  uint64_t nibbles_ = 0;
};

}  // namespace

HssvOctreeBuffers::HssvOctreeBuffers(const Context& context, const Octree& octree, HssvIds encoding)
    : encoding(encoding), depth(octree.geometry.depth()) {
  constexpr uint64_t kMax = std::numeric_limits<uint32_t>::max();
  const uint64_t nodeCount = octree.geometry.nodeCount();
  if (octree.storedIds() > kMax || octree.groups.size() >= kMax)
    throw std::runtime_error("method hssv: the octree holds more than 2^32 IDs or groups");
  storedIds = uint32_t(octree.storedIds());

  std::vector<uint32_t> firstGroup(octree.nodeFirstGroup.begin(), octree.nodeFirstGroup.end());
  std::vector<glm::uvec2> groupData(octree.groups.size() + 1);
  NibbleWriter nibbles;
  std::vector<uint32_t> idData;
  if (encoding == HssvIds::Expanded) idData.reserve(storedIds);
  for (size_t g = 0; g < octree.groups.size(); ++g) {
    const OctreeGroup& group = octree.groups[g];
    const uint64_t begin = encoding == HssvIds::Compressed ? nibbles.nibbles() : idData.size();
    if (begin > kMax) throw std::runtime_error("method hssv: the octree's IDs take more than 2^32 nibbles");
    groupData[g] = {uint32_t(group.mask) | uint32_t(uint8_t(group.multiplicity)) << 8, uint32_t(begin)};
    const uint8_t* bytes = octree.idBytes.data() + group.byteOffset;
    uint32_t id = std::numeric_limits<uint32_t>::max();  // the first delta counts from -1
    for (uint32_t k = 0; k < group.count; ++k) {
      const uint32_t delta = readVarint(bytes);
      if (encoding == HssvIds::Compressed) {
        nibbles.append(delta);
      } else {
        id += delta + 1;
        idData.push_back(id);
      }
    }
  }
  const uint64_t end = encoding == HssvIds::Compressed ? nibbles.nibbles() : idData.size();
  if (end > kMax) throw std::runtime_error("method hssv: the octree's IDs take more than 2^32 nibbles");
  groupData.back() = {0u, uint32_t(end)};

  // Groups on the path from each node to the root, ignoring masks (an upper bound for any light).
  std::vector<uint32_t> pathGroups(nodeCount, 0);
  for (uint64_t n = 0; n < nodeCount; ++n)
    pathGroups[n] = uint32_t(octree.nodeFirstGroup[n + 1] - octree.nodeFirstGroup[n]) +
                    (n == 0 ? 0 : pathGroups[OctreeGeometry::parent(n)]);
  const auto lowest = pathGroups.begin() + std::ptrdiff_t(OctreeGeometry::levelOffset(depth));
  maxRanges = std::max(1u, *std::max_element(lowest, pathGroups.end()));

  nodeFirstGroup = uploadStorage(context, firstGroup);
  groups = uploadStorage(context, groupData);
  ids = encoding == HssvIds::Compressed ? uploadStorage(context, nibbles.words(), {}, "hssv octree ID nibbles")
                                        : uploadStorage(context, idData, {}, "hssv octree IDs");
}

}  // namespace sombra::gpu
