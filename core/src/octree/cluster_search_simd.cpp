// ClusterExtractor's SIMD kernels (Google Highway, dynamic dispatch). Mul, Add, Min and Max in
// facing()'s order and never MulAdd, so that a lane rounds exactly like the scalar facing(), brute
// force's kernel and hssv_cluster_list.comp.glsl's boxFacing().
#undef HWY_TARGET_INCLUDE
// Found through the module's private include directory (core/src); foreach_target.h re-includes
// this file once per target.
#define HWY_TARGET_INCLUDE "octree/cluster_search_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <algorithm>

#include "cluster_kernels.hpp"
#include "silhouette/edge_plane_multiplicities-inl.h"
#include "sombra/octree/edge_clusters.hpp"
#include "sombra/silhouette/edge_planes.hpp"

HWY_BEFORE_NAMESPACE();
namespace sombra::cluster_kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

constexpr size_t kMaxLanes = 16;
constexpr uint32_t kClusterSize = EdgeClusterLayout::kClusterSize;
constexpr uint32_t kBlocks = kClusterSize / EdgePlanes::kLanes;

// Per lane, the sign that facing(plane, light) certainly has for every plane of box j of the
// lanes' clusters (+1 or -1 as all-ones masks), as boxFacing() decides it: low sums the minima of
// the products with the box's two corners, high their maxima.
template <class D, class V>
HWY_INLINE void BoxFacing(D d, const float* bounds, size_t stride, uint32_t j, const V* light, hn::Mask<D>& positive,
                          hn::Mask<D>& negative) {
  const float* lo = bounds + 4 * j * stride;
  const float* hi = lo + 4 * stride;
  V low, high;
  for (int k = 0; k < 4; ++k) {
    const V a = hn::Mul(hn::Load(d, lo + k * stride), light[k]);
    const V b = hn::Mul(hn::Load(d, hi + k * stride), light[k]);
    low = k == 0 ? hn::Min(a, b) : hn::Add(low, hn::Min(a, b));
    high = k == 0 ? hn::Max(a, b) : hn::Add(high, hn::Max(a, b));
  }
  positive = hn::Gt(low, hn::Zero(d));
  negative = hn::Lt(high, hn::Zero(d));
}

uint32_t KeptClusters(const float* bounds, size_t stride, uint32_t count, const float* light, uint32_t* list) {
  const hn::CappedTag<float, kMaxLanes> df;
  const hn::RebindToUnsigned<decltype(df)> du;
  using V = hn::Vec<decltype(df)>;
  const V l[4] = {hn::Set(df, light[0]), hn::Set(df, light[1]), hn::Set(df, light[2]), hn::Set(df, light[3])};
  const size_t n = hn::Lanes(df);
  uint32_t kept = 0;
  for (uint32_t first = 0; first < count; first += static_cast<uint32_t>(n)) {
    hn::Mask<decltype(df)> p0, n0, p1, n1;
    BoxFacing(df, bounds + first, stride, 0, l, p0, n0);
    BoxFacing(df, bounds + first, stride, 2, l, p1, n1);
    const auto skipped = hn::Or(hn::And(p0, p1), hn::And(n0, n1));
    const auto keep = hn::RebindMask(du, hn::AndNot(skipped, hn::FirstN(df, count - first)));
    // Compress in a register and store the whole vector: list has room for the tail.
    hn::StoreU(hn::Compress(hn::Iota(du, first), keep), du, list + kept);
    kept += static_cast<uint32_t>(hn::CountTrue(du, keep));
  }
  return kept;
}

// How many listed clusters ahead of the one tested their blocks are tested and their planes
// prefetched: the kept clusters lie anywhere in the copy, too far apart and too short (2 KiB) for
// the hardware prefetcher.
constexpr uint32_t kPrefetchAhead = 8;

// Bit b set where block b of the cluster is skipped: its two boxes (blockBounds, 16 rows of its
// four blocks) tested as the clusters' are, four blocks a vector.
template <class D, class V>
HWY_INLINE uint32_t SkippedBlocks(D d4, const float* blockBounds, const V* l) {
  hn::Mask<D> p0, n0, p1, n1;
  BoxFacing(d4, blockBounds, kBlocks, 0, l, p0, n0);
  BoxFacing(d4, blockBounds, kBlocks, 2, l, p1, n1);
  uint8_t bits[8] = {};
  hn::StoreMaskBits(d4, hn::Or(hn::And(p0, p1), hn::And(n0, n1)), bits);
  return bits[0];
}

uint32_t StreamClusters(const float* planes, const uint32_t* ids, const float* blockBounds, uint32_t slotCount,
                        const uint32_t* list, uint32_t count, const float* light, int8_t* multiplicities) {
  constexpr size_t kLanes = EdgePlanes::kLanes;
  const hn::CappedTag<float, kLanes> df;
  const hn::RebindToSigned<decltype(df)> di;
  const hn::RebindToUnsigned<decltype(df)> du;
  const size_t n = hn::Lanes(df);
  const auto lx = hn::Set(df, light[0]), ly = hn::Set(df, light[1]);
  const auto lz = hn::Set(df, light[2]), lw = hn::Set(df, light[3]);
  const size_t floatsPerBlock = size_t{slotCount} * 4 * kLanes;
  const size_t floatsPerCluster = kBlocks * floatsPerBlock;
  HWY_ALIGN uint32_t foundIds[kMaxLanes];
  HWY_ALIGN int32_t foundMultiplicities[kMaxLanes];
  const hn::CappedTag<float, kBlocks> d4;
  using V4 = hn::Vec<decltype(d4)>;
  const V4 l4[4] = {hn::Set(d4, light[0]), hn::Set(d4, light[1]), hn::Set(d4, light[2]), hn::Set(d4, light[3])};
  uint32_t skipped[kPrefetchAhead];  // SkippedBlocks() of the clusters ahead, by c % kPrefetchAhead
  // The blocks' boxes of cluster c + kPrefetchAhead are prefetched when cluster c's are tested.
  const auto prefetchBounds = [&](uint32_t c) {
    if (!blockBounds || c >= count) return;
    const float* box = blockBounds + size_t{list ? list[c] : c} * 16 * kBlocks;
    for (uint32_t f = 0; f < 16 * kBlocks; f += 16) __builtin_prefetch(box + f);
  };
  const auto prepare = [&](uint32_t c) {
    const uint32_t cluster = list ? list[c] : c;
    prefetchBounds(c + kPrefetchAhead);
    const uint32_t skip = blockBounds ? SkippedBlocks(d4, blockBounds + size_t{cluster} * 16 * kBlocks, l4) : 0;
    skipped[c % kPrefetchAhead] = skip;
    for (uint32_t b = 0; b < kBlocks; ++b) {
      if (skip >> b & 1) continue;
      const float* p = planes + size_t{cluster} * floatsPerCluster + b * floatsPerBlock;
      for (size_t f = 0; f < floatsPerBlock; f += 16) __builtin_prefetch(p + f);
      __builtin_prefetch(ids + size_t{cluster} * kClusterSize + b * kLanes);
    }
  };
  for (uint32_t c = 0; c < std::min(count, kPrefetchAhead); ++c) prefetchBounds(c);
  for (uint32_t c = 0; c < std::min(count, kPrefetchAhead); ++c) prepare(c);
  uint32_t found = 0;
  for (uint32_t c = 0; c < count; ++c) {
    const uint32_t cluster = list ? list[c] : c;
    const uint32_t skip = skipped[c % kPrefetchAhead];
    if (c + kPrefetchAhead < count) prepare(c + kPrefetchAhead);
    const float* clusterPlanes = planes + size_t{cluster} * floatsPerCluster;
    const uint32_t* clusterIds = ids + size_t{cluster} * kClusterSize;
    for (uint32_t b = 0; b < kBlocks; ++b) {
      if (skip >> b & 1) continue;
      const float* block = clusterPlanes + b * floatsPerBlock;
      for (size_t g = 0; g < kLanes; g += n) {
        const auto m = edge_planes::HWY_NAMESPACE::BlockMultiplicities(df, di, block, g, slotCount, lx, ly, lz, lw);
        const auto silhouette = hn::Ne(m, hn::Zero(di));
        if (hn::AllFalse(di, silhouette)) continue;
        // Compressed in registers and stored whole: a compressing store is microcoded on some CPUs
        // and its bytes do not forward to the loads right after it.
        const size_t k = hn::CountTrue(di, silhouette);
        hn::Store(hn::Compress(m, silhouette), di, foundMultiplicities);
        const auto blockIds = hn::Load(du, clusterIds + b * kLanes + g);
        hn::Store(hn::Compress(blockIds, hn::RebindMask(du, silhouette)), du, foundIds);
        for (size_t e = 0; e < k; ++e) multiplicities[foundIds[e]] = static_cast<int8_t>(foundMultiplicities[e]);
        found += static_cast<uint32_t>(k);
      }
    }
  }
  return found;
}

}  // namespace sombra::cluster_kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace sombra::cluster_kernels {

HWY_EXPORT(KeptClusters);
HWY_EXPORT(StreamClusters);

uint32_t keptClusters(const float* bounds, size_t stride, uint32_t count, const glm::vec4& light, uint32_t* list) {
  const float l[4] = {light.x, light.y, light.z, light.w};
  return HWY_DYNAMIC_DISPATCH(KeptClusters)(bounds, stride, count, l, list);
}

uint32_t streamClusters(const float* planes, const uint32_t* ids, const float* blockBounds, uint32_t slotCount,
                        const uint32_t* list, uint32_t count, const glm::vec4& light, int8_t* multiplicities) {
  const float l[4] = {light.x, light.y, light.z, light.w};
  return HWY_DYNAMIC_DISPATCH(StreamClusters)(planes, ids, blockBounds, slotCount, list, count, l, multiplicities);
}

}  // namespace sombra::cluster_kernels
#endif
