#pragma once
// The reference-edge planes of every edge instance, one instance after another, for random
// access by instance ID (the octree reads scattered instances; brute force streams EdgePlanes).
// Slot s of instance i is oppositeOrder * trianglePlanes[oppositeTriangle] of its s-th opposite
// vertex, so facing(slot plane, light) is that triangle's contribution to the multiplicity of
// A->B bit for bit (negation is exact); unused slots are zero planes and contribute 0. The planes
// start on a cache line, so that an instance of two slots (32 bytes) lies in one line: one miss;
// in huge pages, so that the miss is not also a TLB miss.
#include <cstdint>

#include <glm/glm.hpp>

#include "sombra/topology/adjacency.hpp"
#include "sombra/util/huge_pages.hpp"

namespace sombra {

class InstancePlanes {
 public:
  InstancePlanes() = default;
  explicit InstancePlanes(const EdgeAdjacency& adjacency);

  uint32_t instanceCount() const { return instanceCount_; }
  uint32_t slotCount() const { return slotCount_; }  // largest opposite count of any instance
  const glm::vec4* slots(uint32_t instance) const {
    return reinterpret_cast<const glm::vec4*>(planes_.get()) + size_t{instance} * slotCount_;
  }

  // The ReferenceEdge multiplicity of the instance towards the homogeneous light: the sum of
  // facing() over its slots, exactly what brute-force extraction computes.
  int multiplicity(uint32_t instance, const glm::vec4& light) const {
    const glm::vec4* p = slots(instance);
    int m = 0;
    for (uint32_t s = 0; s < slotCount_; ++s) m += facing(p[s], light);
    return m;
  }

 private:
  uint32_t instanceCount_ = 0;
  uint32_t slotCount_ = 0;
  HugePagesArray<float> planes_;  // 4 floats per slot
};

}  // namespace sombra
