// The octree traversal's SIMD parts (Google Highway, dynamic dispatch): the path groups' IDs
// decoded a block at a time, PE instances tested a vector of lanes at a time with their planes
// gathered, and the ascending drain of AscendingEdges. Mul and Add in facing()'s order and never
// MulAdd, so that every lane rounds exactly like the scalar InstancePlanes::multiplicity() and
// brute force.
#undef HWY_TARGET_INCLUDE
// Found through the module's private include directory (core/src); foreach_target.h re-includes
// this file once per target.
#define HWY_TARGET_INCLUDE "octree/traversal_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "sombra/octree/id_blocks.hpp"
#include "traversal_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace sombra::octree_kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The multiplicities of the instances ids[0 .. count) (count a multiple of the lane count), their
// slot planes gathered from `planes` (slotCount vec4 per instance).
HWY_INLINE void PotentialMultiplicities(const float* planes, uint32_t slotCount, const uint32_t* ids, uint32_t count,
                                        const float* light, int32_t* multiplicities) {
  const hn::CappedTag<float, 16> df;
  const hn::RebindToSigned<decltype(df)> di;
  const auto lx = hn::Set(df, light[0]), ly = hn::Set(df, light[1]);
  const auto lz = hn::Set(df, light[2]), lw = hn::Set(df, light[3]);
  const auto zero = hn::Zero(df);
  const auto floatsPerInstance = hn::Set(di, static_cast<int32_t>(slotCount * 4));
  const size_t n = hn::Lanes(df);
  for (size_t first = 0; first < count; first += n) {
    const auto base = hn::Mul(hn::BitCast(di, hn::LoadU(hn::RebindToUnsigned<decltype(df)>(), ids + first)),
                              floatsPerInstance);
    auto m = hn::Zero(di);
    for (uint32_t s = 0; s < slotCount; ++s) {
      const auto x = hn::Add(base, hn::Set(di, static_cast<int32_t>(s * 4)));
      auto dot = hn::Mul(hn::GatherIndex(df, planes, x), lx);
      dot = hn::Add(dot, hn::Mul(hn::GatherIndex(df, planes + 1, x), ly));
      dot = hn::Add(dot, hn::Mul(hn::GatherIndex(df, planes + 2, x), lz));
      dot = hn::Add(dot, hn::Mul(hn::GatherIndex(df, planes + 3, x), lw));
      // A true mask lane is all ones, i.e. -1.
      m = hn::Sub(m, hn::VecFromMask(di, hn::RebindMask(di, hn::Gt(dot, zero))));
      m = hn::Add(m, hn::VecFromMask(di, hn::RebindMask(di, hn::Lt(dot, zero))));
    }
    hn::StoreU(m, di, multiplicities + first);
  }
}

// How many PE instances ahead of the one tested their planes are prefetched: enough misses in
// flight to cover the memory latency, while the lines prefetched stay in the first-level cache.
constexpr uint32_t kPrefetchAhead = 96;

uint32_t AddPathGroups(const PathGroup* groups, size_t groupCount, const float* planes, uint32_t slotCount,
                       const float* light, int8_t* multiplicities) {
  constexpr uint32_t kMaxLanes = 16;
  const size_t lanes = hn::Lanes(hn::CappedTag<float, kMaxLanes>());
  const size_t floatsPerInstance = size_t{slotCount} * 4;
  // The PE IDs of all the groups in one list (a light's are ~21 k on Conference, 86 KB, in the
  // second-level cache), so that the prefetch runs kPrefetchAhead instances ahead of the tests
  // across the groups' boundaries, and the SE stores between decoding and testing overlap with
  // the first misses. Rounded up to whole vectors; the tail lanes repeat the last ID.
  thread_local std::vector<uint32_t> potential;
  size_t potentialCount = 0;
  for (size_t g = 0; g < groupCount; ++g)
    if (groups[g].multiplicity == 0) potentialCount += groups[g].count;
  if (potential.size() < potentialCount + kMaxLanes) potential.resize(potentialCount + kMaxLanes);
  uint32_t* const ids = potential.data();
  size_t k = 0;
  for (size_t g = 0; g < groupCount; ++g)
    if (groups[g].multiplicity == 0) forEachGroupId(groups[g].bytes, groups[g].count, [&](uint32_t i) { ids[k++] = i; });
  const size_t ahead = std::min<size_t>(kPrefetchAhead, potentialCount);
  for (k = 0; k < ahead; ++k) __builtin_prefetch(planes + ids[k] * floatsPerInstance);

  for (size_t g = 0; g < groupCount; ++g) {
    const PathGroup group = groups[g];
    if (group.multiplicity == 0) continue;
    const int8_t multiplicity = group.multiplicity;
    forEachGroupId(group.bytes, group.count, [=](uint32_t id) { multiplicities[id] = multiplicity; });
  }
  if (potentialCount == 0) return 0;

  // A vector of PE instances at a time; results are stored without a branch.
  const size_t padded = (potentialCount + lanes - 1) / lanes * lanes;
  for (k = potentialCount; k < padded; ++k) ids[k] = ids[potentialCount - 1];
  int32_t m[kMaxLanes];
  uint32_t found = 0;
  for (size_t first = 0; first < padded; first += lanes) {
    const size_t prefetchEnd = std::min(first + lanes + ahead, potentialCount);
    for (k = first + ahead; k < prefetchEnd; ++k) __builtin_prefetch(planes + ids[k] * floatsPerInstance);
    PotentialMultiplicities(planes, slotCount, ids + first, static_cast<uint32_t>(lanes), light, m);
    const size_t n = std::min(lanes, potentialCount - first);
    for (k = 0; k < n; ++k) {
      multiplicities[ids[first + k]] = static_cast<int8_t>(m[k]);
      found += m[k] != 0;
    }
  }
  return found;
}

size_t DrainAscending(int8_t* multiplicities, size_t blockCount, uint32_t bpm, uint32_t* out) {
  constexpr uint32_t kBlock = AscendingEdges::kBlock;
  const hn::CappedTag<int32_t, 16> di;
  const hn::RebindToUnsigned<decltype(di)> du;
  const hn::Rebind<int8_t, decltype(di)> d8;
  const size_t n = hn::Lanes(di);
  const auto multiplicityBits = hn::Set(du, (1u << bpm) - 1u);
  // Iota is built through memory on some targets: once, outside the loop.
  const auto lanes = hn::ShiftLeftSame(hn::Iota(du, 0), static_cast<int>(bpm));
  uint32_t* const begin = out;
  for (size_t b = 0; b < blockCount; ++b) {
    int8_t* block = multiplicities + b * kBlock;
    uint64_t any = 0;
    for (uint32_t w = 0; w < kBlock; w += 8) {
      uint64_t bytes;
      std::memcpy(&bytes, block + w, 8);
      any |= bytes;
    }
    if (any == 0) continue;
    // No branch per vector: with ~20% of the instances silhouette, whether a vector holds an edge
    // is what the predictor cannot guess, and an empty vector's store is overwritten by the next.
    for (size_t w = 0; w < kBlock; w += n) {
      const auto m = hn::PromoteTo(di, hn::LoadU(d8, block + w));
      const auto edges = hn::RebindMask(du, hn::Ne(m, hn::Zero(di)));
      const auto encoded = hn::Or(hn::Add(lanes, hn::Set(du, static_cast<uint32_t>(b * kBlock + w) << bpm)),
                                  hn::And(hn::BitCast(du, m), multiplicityBits));
      // Compress in a register and store the whole vector (the slack past the edges takes its
      // tail): CompressStore's masked store is microcoded on some CPUs.
      hn::StoreU(hn::Compress(encoded, edges), du, out);
      out += hn::CountTrue(du, edges);
    }
    std::memset(block, 0, kBlock);
  }
  return static_cast<size_t>(out - begin);
}

}  // namespace sombra::octree_kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace sombra::octree_kernels {

HWY_EXPORT(AddPathGroups);
HWY_EXPORT(DrainAscending);

uint32_t addPathGroups(const PathGroup* groups, size_t count, const InstancePlanes& planes, const glm::vec4& light,
                       int8_t* multiplicities) {
  const float l[4] = {light.x, light.y, light.z, light.w};
  return HWY_DYNAMIC_DISPATCH(AddPathGroups)(groups, count, &planes.slots(0)->x, planes.slotCount(), l,
                                             multiplicities);
}

size_t drainAscending(AscendingEdges& edges, uint32_t* out, uint32_t bpm) {
  return HWY_DYNAMIC_DISPATCH(DrainAscending)(edges.multiplicities(), edges.blockCount(), bpm, out);
}

}  // namespace sombra::octree_kernels
#endif
