// The multiplicities of a vector of edge instances from their EdgePlanes block (Google Highway,
// included once per target by each kernel's foreach_target): brute force's arithmetic, shared by
// its SIMD kernel and the edge clusters' search so that both round alike, lane for lane. Mul and
// Add in facing()'s order and never MulAdd, so that every lane rounds exactly like facing().
#if defined(SOMBRA_EDGE_PLANE_MULTIPLICITIES_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SOMBRA_EDGE_PLANE_MULTIPLICITIES_INL_H_
#undef SOMBRA_EDGE_PLANE_MULTIPLICITIES_INL_H_
#else
#define SOMBRA_EDGE_PLANE_MULTIPLICITIES_INL_H_
#endif

#include <cstddef>
#include <cstdint>

#include <hwy/highway.h>

#include "sombra/silhouette/edge_planes.hpp"

HWY_BEFORE_NAMESPACE();
namespace sombra::edge_planes::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Per lane the multiplicity (sum over the slots of +1 where the light is in front of the slot's
// plane, -1 where behind) of the Lanes(df) instances from lane g of the block at `block`, whose
// slots are EdgePlanes::kLanes apart per coefficient; `light` splatted into lx..lw.
template <class DF, class DI, class VF = hn::Vec<DF>>
HWY_INLINE hn::Vec<DI> BlockMultiplicities(DF df, DI di, const float* block, size_t g, uint32_t slotCount, VF lx,
                                           VF ly, VF lz, VF lw) {
  constexpr size_t kLanes = EdgePlanes::kLanes;
  const auto zero = hn::Zero(df);
  auto m = hn::Zero(di);
  for (uint32_t s = 0; s < slotCount; ++s) {
    const float* slot = block + size_t{s} * 4 * kLanes + g;
    auto dot = hn::Mul(hn::Load(df, slot), lx);
    dot = hn::Add(dot, hn::Mul(hn::Load(df, slot + kLanes), ly));
    dot = hn::Add(dot, hn::Mul(hn::Load(df, slot + 2 * kLanes), lz));
    dot = hn::Add(dot, hn::Mul(hn::Load(df, slot + 3 * kLanes), lw));
    // A true mask lane is all ones, i.e. -1.
    m = hn::Sub(m, hn::VecFromMask(di, hn::RebindMask(di, hn::Gt(dot, zero))));
    m = hn::Add(m, hn::VecFromMask(di, hn::RebindMask(di, hn::Lt(dot, zero))));
  }
  return m;
}

}  // namespace sombra::edge_planes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif
