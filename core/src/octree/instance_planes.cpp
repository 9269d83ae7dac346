#include "sombra/octree/instance_planes.hpp"

#include <algorithm>

#include <tbb/parallel_for.h>

namespace sombra {

InstancePlanes::InstancePlanes(const EdgeAdjacency& adjacency) : instanceCount_(adjacency.instanceCount()) {
  for (uint32_t i = 0; i < instanceCount_; ++i)
    slotCount_ = std::max(slotCount_, adjacency.instanceFirstOpposite[i + 1] - adjacency.instanceFirstOpposite[i]);
  const size_t floats = std::max<size_t>(size_t{instanceCount_} * slotCount_ * 4, 1);
  planes_ = allocateHugePagesArray<float>(floats);
  glm::vec4* const planes = reinterpret_cast<glm::vec4*>(planes_.get());
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, instanceCount_, 4096), [&](const auto& range) {
    for (uint32_t i = range.begin(); i != range.end(); ++i) {
      glm::vec4* out = planes + size_t{i} * slotCount_;
      for (uint32_t k = adjacency.instanceFirstOpposite[i]; k < adjacency.instanceFirstOpposite[i + 1]; ++k)
        *out++ = static_cast<float>(adjacency.oppositeOrder[k]) * adjacency.trianglePlanes[adjacency.oppositeTriangle[k]];
    }
  });
}

}  // namespace sombra
