// The octree traversal's SIMD parts (Google Highway, dynamic dispatch): PE instances tested a
// vector of lanes at a time with their planes gathered, and the ascending drain of AscendingEdges.
// Mul and Add in facing()'s order and never MulAdd, so that every lane rounds exactly like the
// scalar InstancePlanes::multiplicity() and brute force.
#undef HWY_TARGET_INCLUDE
// Found through the module's private include directory (core/src); foreach_target.h re-includes
// this file once per target.
#define HWY_TARGET_INCLUDE "octree/traversal_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <cstring>

#include "traversal_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace sombra::octree_kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void PotentialMultiplicities(const float* planes, uint32_t slotCount, const uint32_t* ids, uint32_t count,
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

size_t DrainAscending(int8_t* multiplicities, uint8_t* dirty, size_t chunkCount, uint32_t bpm, uint32_t* out) {
  constexpr uint32_t kChunk = AscendingEdges::kChunk;
  const hn::CappedTag<int32_t, 16> di;
  const hn::RebindToUnsigned<decltype(di)> du;
  const hn::Rebind<int8_t, decltype(di)> d8;
  const size_t n = hn::Lanes(di);
  const auto multiplicityBits = hn::Set(du, (1u << bpm) - 1u);
  uint32_t* const begin = out;
  for (size_t c = 0; c < chunkCount; ++c) {
    if (!dirty[c]) continue;
    dirty[c] = 0;
    int8_t* chunk = multiplicities + c * kChunk;
    for (size_t w = 0; w < kChunk; w += n) {
      const auto m = hn::PromoteTo(di, hn::LoadU(d8, chunk + w));
      const auto edges = hn::RebindMask(du, hn::Ne(m, hn::Zero(di)));
      if (hn::AllFalse(du, edges)) continue;
      const auto ids = hn::Iota(du, static_cast<uint32_t>(c * kChunk + w));
      const auto encoded =
          hn::Or(hn::ShiftLeftSame(ids, static_cast<int>(bpm)), hn::And(hn::BitCast(du, m), multiplicityBits));
      out += hn::CompressStore(encoded, edges, du, out);
    }
    std::memset(chunk, 0, kChunk);
  }
  return static_cast<size_t>(out - begin);
}

}  // namespace sombra::octree_kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace sombra::octree_kernels {

HWY_EXPORT(PotentialMultiplicities);
HWY_EXPORT(DrainAscending);

void potentialMultiplicities(const InstancePlanes& planes, const uint32_t* ids, uint32_t count,
                             const glm::vec4& light, int32_t* multiplicities) {
  const float l[4] = {light.x, light.y, light.z, light.w};
  HWY_DYNAMIC_DISPATCH(PotentialMultiplicities)(&planes.slots(0)->x, planes.slotCount(), ids, count, l,
                                                multiplicities);
}

size_t drainAscending(AscendingEdges& edges, uint32_t* out, uint32_t bpm) {
  return HWY_DYNAMIC_DISPATCH(DrainAscending)(edges.multiplicities(), edges.dirty(), edges.chunkCount(), bpm, out);
}

}  // namespace sombra::octree_kernels
#endif
