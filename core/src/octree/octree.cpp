#include "sombra/octree/octree.hpp"

namespace sombra {

uint64_t Octree::storedIds() const {
  uint64_t ids = 0;
  for (const OctreeGroup& g : groups) ids += g.count;
  return ids;
}

}  // namespace sombra
