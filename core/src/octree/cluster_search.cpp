#include "sombra/octree/cluster_search.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include <tbb/parallel_for.h>

#include "ascending_edges.hpp"
#include "cluster_kernels.hpp"
#include "sombra/octree/edge_clusters.hpp"
#include "sombra/silhouette/edge_planes.hpp"
#include "sombra/silhouette/encoding.hpp"
#include "traversal_kernels.hpp"

namespace sombra {
namespace {

constexpr uint32_t kClusterSize = EdgeClusterLayout::kClusterSize;
constexpr uint32_t kLanes = EdgePlanes::kLanes;
constexpr uint32_t kBlocks = kClusterSize / kLanes;
constexpr size_t kVectorSlack = 16;  // room past a kernel's output for its last whole-vector store

size_t floatsPerCluster(uint32_t slotCount) { return size_t{kClusterSize} * slotCount * 4; }

// The planes of `bounded` clusters of two slots and `others` of `otherSlots`.
size_t planeFloats(uint32_t bounded, uint32_t others, uint32_t otherSlots) {
  return bounded * floatsPerCluster(2) + others * floatsPerCluster(otherSlots);
}

}  // namespace

ClusterExtractor::ClusterExtractor(const EdgeAdjacency& adjacency)
    : adjacency_(adjacency), bitsPerMultiplicity_(sombra::bitsPerMultiplicity(adjacency.maxOppositeVertices)) {
  checkEncodableInstances(adjacency.instanceCount(), bitsPerMultiplicity_);
  const EdgeClusterLayout layout = buildEdgeClusters(adjacency);
  clusterCount_ = layout.clusterCount();
  boundedClusters_ = layout.boundedClusters;
  const auto opposites = [&](uint32_t i) {
    return adjacency.instanceFirstOpposite[i + 1] - adjacency.instanceFirstOpposite[i];
  };
  for (size_t s = size_t{boundedClusters_} * kClusterSize; s < layout.slots.size(); ++s)
    if (layout.slots[s] != EdgeClusterLayout::kNoInstance)
      otherSlots_ = std::max(otherSlots_, opposites(EdgeClusterLayout::instanceOf(layout.slots[s])));
  if (otherSlots_ > 127) throw std::length_error(std::to_string(otherSlots_) + " opposites of one edge instance");

  const size_t boundedFloats = boundedClusters_ * floatsPerCluster(2);
  planes_ = allocateHugePagesArray<float>(planeFloats(boundedClusters_, clusterCount_ - boundedClusters_, otherSlots_));
  ids_ = hwy::AllocateAligned<uint32_t>(std::max<size_t>(layout.slots.size(), 1));
  if (!ids_) throw std::bad_alloc();
  // Slot s's planes in EdgePlanes' order within its block, as brute force holds them.
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, clusterCount_, 64), [&](const auto& range) {
    for (uint32_t c = range.begin(); c != range.end(); ++c) {
      const bool bounded = c < boundedClusters_;
      const uint32_t slotCount = bounded ? 2 : otherSlots_;
      float* cluster = planes_.get() + (bounded ? c * floatsPerCluster(2)
                                                : boundedFloats + (c - boundedClusters_) * floatsPerCluster(slotCount));
      for (uint32_t k = 0; k < kClusterSize; ++k) {
        const uint32_t word = layout.slots[size_t{c} * kClusterSize + k];
        const uint32_t i = word == EdgeClusterLayout::kNoInstance ? 0 : EdgeClusterLayout::instanceOf(word);
        ids_[size_t{c} * kClusterSize + k] = i;
        if (word == EdgeClusterLayout::kNoInstance) continue;
        storeInstancePlanes(adjacency, i, cluster + k / kLanes * (size_t{slotCount} * 4 * kLanes), k % kLanes);
      }
    }
  });
  boundStride_ = (size_t{boundedClusters_} + kLanes - 1) / kLanes * kLanes;
  bounds_ = hwy::AllocateAligned<float>(std::max<size_t>(16 * boundStride_, 1));
  if (!bounds_) throw std::bad_alloc();
  std::fill(bounds_.get(), bounds_.get() + 16 * boundStride_, 0.0f);
  for (uint32_t c = 0; c < boundedClusters_; ++c)
    for (uint32_t j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) bounds_[(4 * j + k) * boundStride_ + c] = layout.bounds[4 * c + j][k];
  // The blocks' boxes, as the layout bounds its clusters (an empty block's stays zero: not skipped).
  blockBounds_ = hwy::AllocateAligned<float>(std::max<size_t>(size_t{boundedClusters_} * 16 * kBlocks, 1));
  if (!blockBounds_) throw std::bad_alloc();
  std::fill(blockBounds_.get(), blockBounds_.get() + size_t{boundedClusters_} * 16 * kBlocks, 0.0f);
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, boundedClusters_, 64), [&](const auto& range) {
    for (uint32_t c = range.begin(); c != range.end(); ++c) {
      float* box = blockBounds_.get() + size_t{c} * 16 * kBlocks;
      for (uint32_t k = 0; k < kClusterSize; ++k) {
        const uint32_t word = layout.slots[size_t{c} * kClusterSize + k];
        if (word == EdgeClusterLayout::kNoInstance) continue;
        const std::array<glm::vec4, 2> q = *orientedPlanes(adjacency, EdgeClusterLayout::instanceOf(word));
        const uint32_t b = k / kLanes;
        for (uint32_t j = 0; j < 2; ++j)
          for (int x = 0; x < 4; ++x) {
            float& lo = box[(8 * j + x) * kBlocks + b];
            float& hi = box[(8 * j + 4 + x) * kBlocks + b];
            lo = k % kLanes == 0 ? q[j][x] : std::min(lo, q[j][x]);
            hi = k % kLanes == 0 ? q[j][x] : std::max(hi, q[j][x]);
          }
      }
    }
  });
}

size_t ClusterExtractor::bytes() const {
  const size_t floats = planeFloats(boundedClusters_, clusterCount_ - boundedClusters_, otherSlots_) +
                        16 * boundStride_ + size_t{boundedClusters_} * 16 * kBlocks;
  return floats * sizeof(float) + size_t{clusterCount_} * kClusterSize * sizeof(uint32_t);
}

Silhouette ClusterExtractor::extract(const glm::vec4& light, ClusterCounts* counts) const {
  Silhouette result;
  extract(light, result, counts);
  return result;
}

void ClusterExtractor::extract(const glm::vec4& light, Silhouette& out, ClusterCounts* counts) const {
  checkSilhouetteLight(light);
  thread_local std::vector<uint32_t> kept;
  thread_local AscendingEdges edges;
  if (kept.size() < boundedClusters_ + kVectorSlack) kept.resize(boundedClusters_ + kVectorSlack);
  if (edges.capacity() != adjacency_.instanceCount()) edges.reset(adjacency_.instanceCount());
  const uint32_t keptCount =
      cluster_kernels::keptClusters(bounds_.get(), boundStride_, boundedClusters_, light, kept.data());
  int8_t* const multiplicities = edges.multiplicities();
  uint32_t found = cluster_kernels::streamClusters(planes_.get(), ids_.get(), blockBounds_.get(), 2, kept.data(),
                                                   keptCount, light, multiplicities);
  found += cluster_kernels::streamClusters(planes_.get() + boundedClusters_ * floatsPerCluster(2),
                                           ids_.get() + size_t{boundedClusters_} * kClusterSize, nullptr, otherSlots_,
                                           nullptr, clusterCount_ - boundedClusters_, light, multiplicities);
  out.bitsPerMultiplicity = bitsPerMultiplicity_;
  out.encoded.resize(size_t{found} + kVectorSlack);
  out.encoded.resize(octree_kernels::drainAscending(edges, out.encoded.data(), bitsPerMultiplicity_));
  if (counts) *counts = {boundedClusters_, boundedClusters_ - keptCount, keptCount + clusterCount_ - boundedClusters_};
}

}  // namespace sombra
