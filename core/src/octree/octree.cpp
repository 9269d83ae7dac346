#include "sombra/octree/octree.hpp"

namespace sombra {
namespace {

uint64_t idsOf(const std::vector<OctreeGroup>& groups) {
  uint64_t ids = 0;
  for (const OctreeGroup& g : groups) ids += g.count;
  return ids;
}

}  // namespace

uint64_t Octree::storedIds() const { return idsOf(groups); }

uint64_t OutsideHierarchy::storedIds() const {
  uint64_t ids = 0;
  for (const OutsideFaceTree& f : faces) ids += idsOf(f.groups);
  return ids;
}

uint64_t OutsideHierarchy::bytes() const {
  uint64_t bytes = 0;
  for (const OutsideFaceTree& f : faces)
    bytes += f.nodeFirstGroup.size() * sizeof(uint64_t) + f.groups.size() * sizeof(OctreeGroup) + f.idBytes.size();
  return bytes;
}

}  // namespace sombra
