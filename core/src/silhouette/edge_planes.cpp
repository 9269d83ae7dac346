#include "sombra/silhouette/edge_planes.hpp"

#include <algorithm>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "sombra/silhouette/encoding.hpp"
#include "sombra/silhouette/silhouette.hpp"

namespace sombra {

static_assert(HWY_ALIGNMENT >= 64, "plane blocks must be 64-byte aligned for full-vector loads");

uint32_t maxOppositesPerInstance(const EdgeAdjacency& adj) {
  uint32_t slots = 0;
  for (uint32_t i = 0; i < adj.instanceCount(); ++i)
    slots = std::max(slots, adj.instanceFirstOpposite[i + 1] - adj.instanceFirstOpposite[i]);
  return slots;
}

void storeInstancePlanes(const EdgeAdjacency& adj, uint32_t instance, float* block, uint32_t lane) {
  const uint32_t first = adj.instanceFirstOpposite[instance];
  for (uint32_t k = first; k < adj.instanceFirstOpposite[instance + 1]; ++k) {
    const glm::vec4& p = adj.trianglePlanes[adj.oppositeTriangle[k]];
    const glm::vec4 plane = adj.oppositeOrder[k] > 0 ? p : -p;
    float* slot = block + size_t{k - first} * 4 * EdgePlanes::kLanes + lane;
    for (int c = 0; c < 4; ++c) slot[c * EdgePlanes::kLanes] = plane[c];
  }
}

EdgePlanes::EdgePlanes(const EdgeAdjacency& adj)
    : instanceCount_(adj.instanceCount()),
      blockCount_((size_t{adj.instanceCount()} + kLanes - 1) / kLanes),
      slotCount_(maxOppositesPerInstance(adj)),
      bitsPerMultiplicity_(sombra::bitsPerMultiplicity(adj.maxOppositeVertices)) {
  checkEncodableInstances(instanceCount_, bitsPerMultiplicity_);
  if (blockCount_ == 0) return;
  data_ = hwy::AllocateAligned<float>(blockCount_ * floatsPerBlock());
  if (!data_) throw std::bad_alloc();

  tbb::parallel_for(tbb::blocked_range<size_t>(0, blockCount_, 256), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t b = r.begin(); b != r.end(); ++b) {
      float* block = data_.get() + b * floatsPerBlock();
      std::fill(block, block + floatsPerBlock(), 0.0f);
      for (uint32_t lane = 0; lane < kLanes; ++lane) {
        const size_t i = b * kLanes + lane;
        if (i >= instanceCount_) break;
        storeInstancePlanes(adj, uint32_t(i), block, lane);
      }
    }
  });
}

}  // namespace sombra
