#include "sombra/octree/instance_planes.hpp"

#include <algorithm>

#include <tbb/parallel_for.h>

namespace sombra {

InstancePlanes::InstancePlanes(const EdgeAdjacency& adjacency) : instanceCount_(adjacency.instanceCount()) {
  for (uint32_t i = 0; i < instanceCount_; ++i)
    slotCount_ = std::max(slotCount_, adjacency.instanceFirstOpposite[i + 1] - adjacency.instanceFirstOpposite[i]);
  planes_.assign(size_t{instanceCount_} * slotCount_, glm::vec4(0.0f));
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, instanceCount_, 4096), [&](const auto& range) {
    for (uint32_t i = range.begin(); i != range.end(); ++i) {
      glm::vec4* out = planes_.data() + size_t{i} * slotCount_;
      for (uint32_t k = adjacency.instanceFirstOpposite[i]; k < adjacency.instanceFirstOpposite[i + 1]; ++k)
        *out++ = static_cast<float>(adjacency.oppositeOrder[k]) * adjacency.trianglePlanes[adjacency.oppositeTriangle[k]];
    }
  });
}

}  // namespace sombra
