// ReferenceEdge SIMD kernel (Google Highway, dynamic dispatch): the scalar kernel's arithmetic on
// up to 16 lanes, Mul and Add in facing()'s order and never MulAdd, so that every lane rounds
// exactly like facing() and all kernels return the same silhouette.
#undef HWY_TARGET_INCLUDE
// Found through the module's private include directory (core/src); foreach_target.h re-includes
// this file once per target.
#define HWY_TARGET_INCLUDE "silhouette/reference_edge_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include "kernels.hpp"
#include "silhouette/edge_plane_multiplicities-inl.h"
#include "sombra/silhouette/extractor.hpp"

HWY_BEFORE_NAMESPACE();
namespace sombra::kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

size_t ReferenceEdgeBlocks(const float* planes, size_t floatsPerBlock, uint32_t slotCount, size_t firstBlock,
                           size_t lastBlock, const float* light, uint32_t bpm, uint32_t* out) {
  constexpr size_t kLanes = EdgePlanes::kLanes;
  const hn::CappedTag<float, kLanes> df;
  const hn::RebindToSigned<decltype(df)> di;
  const hn::RebindToUnsigned<decltype(df)> du;
  const size_t n = hn::Lanes(df);
  const auto lx = hn::Set(df, light[0]), ly = hn::Set(df, light[1]);
  const auto lz = hn::Set(df, light[2]), lw = hn::Set(df, light[3]);
  const auto multiplicityBits = hn::Set(du, (1u << bpm) - 1u);
  uint32_t* const begin = out;
  for (size_t b = firstBlock; b < lastBlock; ++b) {
    const float* block = planes + b * floatsPerBlock;
    for (size_t g = 0; g < kLanes; g += n) {
      const auto m = edge_planes::HWY_NAMESPACE::BlockMultiplicities(df, di, block, g, slotCount, lx, ly, lz, lw);
      const auto silhouette = hn::RebindMask(du, hn::Ne(m, hn::Zero(di)));
      if (hn::AllFalse(du, silhouette)) continue;
      const auto ids = hn::Iota(du, static_cast<uint32_t>(b * kLanes + g));
      const auto encoded =
          hn::Or(hn::ShiftLeftSame(ids, static_cast<int>(bpm)), hn::And(hn::BitCast(du, m), multiplicityBits));
      out += hn::CompressStore(encoded, silhouette, du, out);
    }
  }
  return static_cast<size_t>(out - begin);
}

const char* TargetName() { return hwy::TargetName(HWY_TARGET); }

}  // namespace sombra::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace sombra::kernels {

HWY_EXPORT(ReferenceEdgeBlocks);
HWY_EXPORT(TargetName);

size_t referenceEdgeSimd(const EdgePlanes& planes, size_t firstBlock, size_t lastBlock, const glm::vec4& light,
                         uint32_t* out) {
  if (firstBlock >= lastBlock) return 0;
  const float l[4] = {light.x, light.y, light.z, light.w};
  return HWY_DYNAMIC_DISPATCH(ReferenceEdgeBlocks)(planes.block(0), planes.floatsPerBlock(), planes.slotCount(),
                                                   firstBlock, lastBlock, l, planes.bitsPerMultiplicity(), out);
}

const char* dispatchedTargetName() { return HWY_DYNAMIC_DISPATCH(TargetName)(); }

}  // namespace sombra::kernels

namespace sombra {

const char* simdTargetName() { return kernels::dispatchedTargetName(); }

}  // namespace sombra
#endif
