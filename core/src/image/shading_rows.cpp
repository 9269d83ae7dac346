// shadeGBuffer()'s per-pixel formula a vector of pixels at a time: the same float operations in
// the same order as the scalar code (Mul and Add, never MulAdd; the project compiles with
// -ffp-contract=off), so every value, and every byte, is the scalar one.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "image/shading_rows.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <algorithm>

#include "image/shading_rows.hpp"
#include "sombra/image/shading.hpp"

HWY_BEFORE_NAMESPACE();
namespace sombra::shading_kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void ShadePixelsImpl(const GBuffer& gbuffer, const ShadingLight* lights, size_t lightCount, const float* baseColor,
                     const SrgbSteps& srgb, const uint8_t* background, size_t first, size_t last, uint8_t* rgb) {
  const hn::CappedTag<float, 16> df;
  const hn::RebindToSigned<decltype(df)> di;
  const hn::RebindToUnsigned<decltype(df)> du;
  const size_t n = hn::Lanes(df);
  const float* position = &gbuffer.position[0].x;
  const float* normal = &gbuffer.normal[0].x;
  const auto zero = hn::Zero(df), one = hn::Set(df, 1.0f);
  const auto noHit = hn::Set(du, GBuffer::kNoHit);
  // Encodes a vector of linear values as sRGB bytes (in 32-bit lanes).
  const auto encode = [&](hn::Vec<decltype(df)> c) {
    const auto positive = hn::Gt(c, zero);  // false for NaN
    const auto below = hn::Lt(c, one);
    const auto bucket = hn::BitCast(di, hn::ShiftRight<15>(hn::BitCast(du, hn::IfThenElse(hn::And(positive, below), c, zero))));
    auto k = hn::GatherIndex(di, srgb.start, bucket);
    // Step up while c reaches the next step; at most a few times.
    for (;;) {
      const auto next = hn::GatherIndex(df, srgb.step + 1, k);
      const auto up = hn::And(hn::And(positive, below), hn::Ge(c, next));
      if (hn::AllFalse(df, up)) break;
      k = hn::Add(k, hn::IfThenElseZero(hn::RebindMask(di, up), hn::Set(di, 1)));
    }
    k = hn::IfThenElse(hn::RebindMask(di, positive), k, hn::Zero(di));
    return hn::IfThenElse(hn::RebindMask(di, hn::And(positive, hn::Not(below))), hn::Set(di, 255), k);
  };
  const auto ambient = hn::Set(df, kAmbient), direct1 = hn::Set(df, 1.0f - kAmbient);
  for (size_t i = first; i < last; i += n) {
    const size_t count = std::min(n, last - i);
    hn::Vec<decltype(df)> p0, p1, p2, n0, n1, n2;
    hn::Vec<decltype(du)> triangle;
    if (count == n) {
      hn::LoadInterleaved3(df, position + 3 * i, p0, p1, p2);
      hn::LoadInterleaved3(df, normal + 3 * i, n0, n1, n2);
      triangle = hn::LoadU(du, gbuffer.triangle.data() + i);
    } else {
      // The last pixels of the range, the others repeating the last one.
      alignas(64) float px[16], py[16], pz[16], nx[16], ny[16], nz[16];
      alignas(64) uint32_t ids[16];
      for (size_t k = 0; k < n; ++k) {
        const size_t j = i + std::min(k, count - 1);
        px[k] = position[3 * j], py[k] = position[3 * j + 1], pz[k] = position[3 * j + 2];
        nx[k] = normal[3 * j], ny[k] = normal[3 * j + 1], nz[k] = normal[3 * j + 2];
        ids[k] = gbuffer.triangle[j];
      }
      p0 = hn::Load(df, px), p1 = hn::Load(df, py), p2 = hn::Load(df, pz);
      n0 = hn::Load(df, nx), n1 = hn::Load(df, ny), n2 = hn::Load(df, nz);
      triangle = hn::Load(du, ids);
    }
    const auto surface = hn::Ne(triangle, noHit);
    auto direct = zero;
    for (size_t l = 0; l < lightCount; ++l) {
      alignas(64) int32_t lit[16];
      for (size_t k = 0; k < n; ++k) lit[k] = lights[l].mask[i + std::min(k, count - 1)] ? -1 : 0;
      const auto litMask = hn::RebindMask(df, hn::Ne(hn::Load(di, lit), hn::Zero(di)));
      const glm::vec3& v = lights[l].vector;
      hn::Vec<decltype(df)> t0, t1, t2;
      if (lights[l].directional) {
        t0 = hn::Set(df, v.x), t1 = hn::Set(df, v.y), t2 = hn::Set(df, v.z);
      } else {
        t0 = hn::Sub(hn::Set(df, v.x), p0), t1 = hn::Sub(hn::Set(df, v.y), p1), t2 = hn::Sub(hn::Set(df, v.z), p2);
      }
      const auto length = hn::Sqrt(hn::Add(hn::Add(hn::Mul(t0, t0), hn::Mul(t1, t1)), hn::Mul(t2, t2)));
      const auto dot = hn::Add(hn::Add(hn::Mul(n0, t0), hn::Mul(n1, t1)), hn::Mul(n2, t2));
      const auto cosine = hn::IfThenElseZero(hn::Gt(length, zero), hn::Div(dot, length));
      // std::max(0, cosine): 0 unless 0 < cosine.
      direct = hn::IfThenElse(litMask, hn::Add(direct, hn::IfThenElseZero(hn::Lt(zero, cosine), cosine)), direct);
    }
    const auto scale = hn::Add(ambient, hn::Mul(direct1, direct));
    const auto index = hn::BitCast(di, hn::Mul(hn::IfThenElseZero(surface, triangle), hn::Set(du, 3u)));
    alignas(64) int32_t channel[3][16];
    for (int c = 0; c < 3; ++c) {
      const auto base = hn::GatherIndex(df, baseColor + c, index);
      hn::Store(encode(hn::Mul(base, scale)), di, channel[c]);
    }
    alignas(64) uint32_t hit[16];
    hn::Store(hn::VecFromMask(du, surface), du, hit);
    for (size_t k = 0; k < count; ++k)
      for (int c = 0; c < 3; ++c) rgb[3 * (i + k) + c] = hit[k] ? uint8_t(channel[c][k]) : background[c];
  }
}

}  // namespace sombra::shading_kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace sombra::shading_kernels {

HWY_EXPORT(ShadePixelsImpl);

void shadePixels(const GBuffer& gbuffer, const ShadingLight* lights, size_t lightCount, const float* baseColor,
                 const SrgbSteps& srgb, const uint8_t* background, size_t first, size_t last, uint8_t* rgb) {
  HWY_DYNAMIC_DISPATCH(ShadePixelsImpl)(gbuffer, lights, lightCount, baseColor, srgb, background, first, last, rgb);
}

}  // namespace sombra::shading_kernels
#endif
