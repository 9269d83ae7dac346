// Shadow rays of a tile, traced through a TriangleBvh by the frusta of its groups of rays (Google
// Highway, dynamic dispatch). Every ray is a segment from an exact sample p to a point light L, or the
// open ray from p along the direction D of a directional light.
//
// Frustum: every such segment of a group lies in
//   F = { o + t d : o in [oLow, oHigh], d in [dLow, dHigh], t in [0, tMax] }:
// a point light has o = L, the box of the group's active rays' float directions q = float(p - L) widened
// by their rounding and by the samples' error, and tMax = 1; a directional light the box of the
// samples widened the same way, d = D and tMax = +inf. For a fixed t the points of F form the box
// [oLow + t dLow, oHigh + t dHigh], so a node's box B meets F iff some t in [0, tMax] has, on
// every axis k,
//   oLow_k + t dLow_k <= B.upper_k  and  oHigh_k + t dHigh_k >= B.lower_k,
// two half-lines in t per axis (dLow_k, dHigh_k are never 0: a 0 is widened to +-1e-30). The
// computed bounds of t carry a relative error below 3.1 float epsilons (one subtraction, one
// reciprocal, one product); a box is culled only when its interval is empty by more than
// kCullSlack relative, so no box meeting F is culled. A group's box is refitted to its rays still
// active after every batch of triangles that occluded some of them.
//
// Groups: one walk of the tree per tile; a node's child is visited for the groups whose frustum
// meets its box, and a leaf's triangles are tested against those groups' vectors only. A tile of
// several 8x8-pixel tiles' rays, one group each, shares the walk near the root; a group's frustum,
// not the whole tile's, far wider than a small triangle, decides which leaves its rays meet.
//
// Triangle test. A ray's q is float(p - anchor) (the anchor: L, or the tile's first sample). For
// triangle T with corners v_j, edges E_j = v_(j+1) - v_j and stored normal n, and s the exact
// sign of the light's side of T's plane (exactLightSide(); s = 0: the light lies in the plane and
// T never occludes), T occludes the ray iff
//   the sample is strictly beyond T's plane from the light:  P . q > c,
//   the crossing lies in the closed triangle:                 m_j . q - o_j >= 0 for every j,
// with, for a point light (V = n . (v0 - L) = det(v0 - L, v1 - L, v2 - L), A_j = v_j - L):
//   P = s n, c = |V|, m_j = s A_j x E_j, o_j = 0
//   (det(v0 - p, v1 - p, v2 - p) = V - n . (p - L), and m_j . (p - L) = s det(A_j, A_(j+1), p - L));
// for a directional light (w_j = det(v_j - p, v_(j+1) - p, D) = (D x E_j) . (p - v_j), V' = v0 - anchor):
//   P = -s n, c = -s n . V', m_j = s D x E_j, o_j = s (D x E_j) . (v_j - anchor).
// Each side is computed in float with a bound on its error, Q being the tile's largest |q| per
// axis, delta the samples' error per coordinate, n_err the stored normal's bound:
//   point V:      n_err |A_0|_1 + 5 eps |n| . |A_0|
//   point P . q:  n_err |Q|_1 + 5 eps |n| . Q + 1.01 delta |n|_1
//   point e_j:    12 eps M_j . Q + 1.01 delta |M_j|_1, M_j = |A_j| x |E_j| (the two products of
//                 each component added): 4.1 eps M_j for the cross product of the rounded A_j and
//                 E_j, eps |m_j| Q for the rounded q, 3 eps M_j . Q for the dot product
//   directional n . D:        n_err |D|_1 + 3 eps |n| . |D|
//   directional P . q - c:    n_err |Q + |V'||_1 + 8 eps |n| . (Q + |V'|) + 1.01 delta |n|_1
//   directional e_j:          12 eps K_j . (Q + |v_j - anchor|) + 1.01 delta |K_j|_1, K_j = |D| x |E_j|
// Every bound is padded by 2^-20 relative (the bounds' own rounding). A ray is occluded by T when
// every sign holds by more than its bound, not occluded when one fails by more than it, and the
// pair is undecided otherwise.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "reference/tile_shadow_kernel.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "sample_position.hpp"
#include "tile_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace sombra::tile_kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

constexpr float kEps = 0x1p-24f;
constexpr float kPad = 1.0f + kCullSlack;


struct ShadowFrustum {
  float originLow[3], originHigh[3];
  float qLow[3], qHigh[3];      // the box of the active rays' q, not widened
  float invLow[3], invHigh[3];  // 1 / dLow_k, 1 / dHigh_k
  bool lowPositive[3], highPositive[3];
  float tMax;
};

// The lanes of vector v (n lanes each, n divides 64) in a RayBits.
HWY_INLINE uint64_t LaneBits(const RayBits& bits, size_t v, size_t n) {
  const size_t first = v * n;
  const uint64_t mask = n >= 64 ? ~0ull : (1ull << n) - 1ull;
  return (bits.word[first >> 6] >> (first & 63)) & mask;
}
HWY_INLINE void OrLaneBits(RayBits& bits, size_t v, size_t n, uint64_t lanes) {
  const size_t first = v * n;
  bits.word[first >> 6] |= lanes << (first & 63);
}
HWY_INLINE void ClearLaneBits(RayBits& bits, size_t v, size_t n, uint64_t lanes) {
  const size_t first = v * n;
  bits.word[first >> 6] &= ~(lanes << (first & 63));
}

// Bits of the children of `node` whose boxes meet the frustum; their entry parameters.
HWY_INLINE uint32_t FrustumChildren(const TriangleBvh::Node& node, const ShadowFrustum& f, float* entry) {
  const hn::CappedTag<float, TriangleBvh::kWidth> dc;
  const size_t n = hn::Lanes(dc);
  uint32_t bits = 0;
  for (size_t c = 0; c < TriangleBvh::kWidth; c += n) {
    auto lower = hn::Zero(dc);
    auto upper = hn::Set(dc, f.tMax);
    for (int k = 0; k < 3; ++k) {
      const auto toUpper = hn::Mul(hn::Sub(hn::Load(dc, node.upper[k] + c), hn::Set(dc, f.originLow[k])),
                                   hn::Set(dc, f.invLow[k]));
      const auto toLower = hn::Mul(hn::Sub(hn::Load(dc, node.lower[k] + c), hn::Set(dc, f.originHigh[k])),
                                   hn::Set(dc, f.invHigh[k]));
      if (f.lowPositive[k])
        upper = hn::Min(upper, toUpper);
      else
        lower = hn::Max(lower, toUpper);
      if (f.highPositive[k])
        lower = hn::Max(lower, toLower);
      else
        upper = hn::Min(upper, toLower);
    }
    const auto meets =
        hn::Le(hn::Mul(lower, hn::Set(dc, 1.0f - kCullSlack)), hn::Mul(upper, hn::Set(dc, 1.0f + kCullSlack)));
    hn::Store(lower, dc, entry + c);
    uint8_t maskBits[8] = {};
    hn::StoreMaskBits(dc, meets, maskBits);
    bits |= (uint32_t(maskBits[0]) & ((1u << n) - 1u)) << c;
  }
  return bits;
}

HWY_INLINE void Cross(const float a[3], const float b[3], float out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

HWY_INLINE void MagnitudeCross(const float a[3], const float b[3], float out[3]) {
  out[0] = std::abs(a[1] * b[2]) + std::abs(a[2] * b[1]);
  out[1] = std::abs(a[2] * b[0]) + std::abs(a[0] * b[2]);
  out[2] = std::abs(a[0] * b[1]) + std::abs(a[1] * b[0]);
}

// The frustum of the rays in `active` among rays [first, end) (multiples of the lane count).
HWY_INLINE void FitFrustum(const ShadowTile& tile, const RayBits& active, const ShadowLight& light, const float* q,
                           size_t first, size_t end, ShadowFrustum& f) {
  const hn::CappedTag<float, 16> df;
  const size_t n = hn::Lanes(df);
  const float* axes[3] = {tile.qx, tile.qy, tile.qz};
  auto lo0 = hn::Set(df, std::numeric_limits<float>::infinity()), lo1 = lo0, lo2 = lo0;
  auto hi0 = hn::Neg(lo0), hi1 = hi0, hi2 = hi0;
  for (size_t v = first / n; v < end / n; ++v) {
    const uint64_t lanes = LaneBits(active, v, n);
    if (lanes == 0) continue;
    uint8_t bytes[8];
    std::memcpy(bytes, &lanes, 8);
    const auto live = hn::LoadMaskBits(df, bytes);
    const auto x = hn::Load(df, axes[0] + v * n), y = hn::Load(df, axes[1] + v * n);
    const auto z = hn::Load(df, axes[2] + v * n);
    lo0 = hn::IfThenElse(live, hn::Min(lo0, x), lo0), hi0 = hn::IfThenElse(live, hn::Max(hi0, x), hi0);
    lo1 = hn::IfThenElse(live, hn::Min(lo1, y), lo1), hi1 = hn::IfThenElse(live, hn::Max(hi1, y), hi1);
    lo2 = hn::IfThenElse(live, hn::Min(lo2, z), lo2), hi2 = hn::IfThenElse(live, hn::Max(hi2, z), hi2);
  }
  const float lows[3] = {hn::GetLane(hn::MinOfLanes(df, lo0)), hn::GetLane(hn::MinOfLanes(df, lo1)),
                         hn::GetLane(hn::MinOfLanes(df, lo2))};
  const float highs[3] = {hn::GetLane(hn::MaxOfLanes(df, hi0)), hn::GetLane(hn::MaxOfLanes(df, hi1)),
                          hn::GetLane(hn::MaxOfLanes(df, hi2))};
  for (int k = 0; k < 3; ++k) {
    f.qLow[k] = lows[k];
    f.qHigh[k] = highs[k];
    // The exact sample p differs from anchor + q by q's rounding and the samples' error.
    const float widen = 2.0f * kEps * q[k] + tile.sampleError + kTiny;
    float dLow, dHigh;
    if (light.directional) {
      // anchor + q computed in float, rounded outwards by a relative 2 eps.
      const float a = tile.anchor[k];
      f.originLow[k] = (a + (lows[k] - widen)) - 2.0f * kEps * (std::abs(a) + std::abs(lows[k]) + widen) - kTiny;
      f.originHigh[k] = (a + (highs[k] + widen)) + 2.0f * kEps * (std::abs(a) + std::abs(highs[k]) + widen) + kTiny;
      dLow = dHigh = light.direction[k];
    } else {
      f.originLow[k] = f.originHigh[k] = light.point[k];
      dLow = lows[k] - widen;
      dHigh = highs[k] + widen;
    }
    if (dLow == 0.0f) dLow = -kTiny;
    if (dHigh == 0.0f) dHigh = kTiny;
    f.invLow[k] = 1.0f / dLow;
    f.invHigh[k] = 1.0f / dHigh;
    f.lowPositive[k] = dLow > 0.0f;
    f.highPositive[k] = dHigh > 0.0f;
  }
  f.tMax = light.directional ? std::numeric_limits<float>::infinity() : 1.0f;
}

// A tile's rays in groups (ShadowTile::groups), one bit each.
using GroupBits = uint32_t;
static_assert(kMaxGroups <= 32 && kGroupAlign % 16 == 0);

// Candidate triangles, set up a vector of them at a time: per triangle the light's side s of its
// plane (0: the bound cannot tell; exactLightSide() then decides), P, the thresholds that P . q
// must exceed for the sample to be surely and possibly beyond the plane, the edge functions' m_j,
// o_j and their bounds; the groups whose rays the triangle is to be tested against all dropped
// where no active ray's computed P . q can exceed the second threshold (over `box`, the box of
// their q, plus twice the dot product's rounding) or the light lies in the plane. (The box of each
// group's rays culls hardly more, and costs a test per group.)
constexpr uint32_t kBatch = 32;  // a multiple of every vector's lane count
constexpr uint32_t kFlushAt = 16;

struct Batch {
  uint32_t count = 0;
  alignas(64) uint32_t index[kBatch];  // into TriangleBvh::triangles()
  alignas(64) GroupBits groups[kBatch];
  alignas(64) float side[kBatch];
  alignas(64) float sure[kBatch];
  alignas(64) float maybe[kBatch];
  alignas(64) float plane[3][kBatch];
  alignas(64) float edge[3][3][kBatch];
  alignas(64) float offset[3][kBatch];
  alignas(64) float bound[3][kBatch];
  alignas(64) uint32_t id[kBatch];
};

template <class D, class V>
HWY_INLINE V Dot3(D, V ax, V ay, V az, V bx, V by, V bz) {
  return hn::MulAdd(ax, bx, hn::MulAdd(ay, by, hn::Mul(az, bz)));
}

void SetUpBatch(Batch& b, const TriangleBvh::Triangle* triangles, const ShadowLight& light, const ShadowTile& tile,
                const float (&box)[2][3], const float* q) {
  // 8 lanes: a batch is often only a few triangles (the occluder cache's, a flush's last ones), and
  // the gathers cost by the lane.
  const hn::CappedTag<float, 8> df;
  const hn::RebindToUnsigned<decltype(df)> du;
  const hn::RebindToSigned<decltype(df)> di;
  using V = hn::Vec<decltype(df)>;
  const size_t n = hn::Lanes(df);
  const float* base = reinterpret_cast<const float*>(triangles);
  const uint32_t* baseBits = reinterpret_cast<const uint32_t*>(triangles);
  static_assert(sizeof(TriangleBvh::Triangle) == 16 * sizeof(float));
  for (uint32_t i = b.count; i < ((b.count + uint32_t(n) - 1) / uint32_t(n)) * uint32_t(n); ++i)
    b.index[i] = 0, b.groups[i] = 0;
  const auto pad = hn::Set(df, kPad), tiny = hn::Set(df, kTiny), zero = hn::Zero(df);
  const V qv[3] = {hn::Set(df, q[0]), hn::Set(df, q[1]), hn::Set(df, q[2])};
  const auto delta = hn::Set(df, 1.01f * tile.sampleError);
  const auto eps = [&](float units) { return hn::Set(df, units * kEps); };
  const auto anchor = [&](int k) { return hn::Set(df, tile.anchor[k]); };
  for (uint32_t i = 0; i < b.count; i += uint32_t(n)) {
    const auto offset = hn::BitCast(di, hn::ShiftLeft<4>(hn::Load(du, b.index + i)));
    V c[3][3];
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[j][k] = hn::GatherIndex(df, base + 3 * j + k, offset);
    const auto id = hn::GatherIndex(du, baseBits + 9, offset);
    const V nv[3] = {hn::GatherIndex(df, base + 10, offset), hn::GatherIndex(df, base + 11, offset),
                     hn::GatherIndex(df, base + 12, offset)};
    const auto ne = hn::GatherIndex(df, base + 13, offset);
    const V an[3] = {hn::Abs(nv[0]), hn::Abs(nv[1]), hn::Abs(nv[2])};
    const auto anSum = hn::Add(hn::Add(an[0], an[1]), an[2]);
    V side, planeVector[3], center, planeBound;
    if (light.directional) {
      // The light's side: n . D.
      const V dir[3] = {hn::Set(df, light.direction[0]), hn::Set(df, light.direction[1]), hn::Set(df, light.direction[2])};
      const auto facing = Dot3(df, nv[0], nv[1], nv[2], dir[0], dir[1], dir[2]);
      const auto ad = hn::Set(df, std::abs(light.direction[0]) + std::abs(light.direction[1]) + std::abs(light.direction[2]));
      const auto facingBound =
          hn::MulAdd(hn::MulAdd(ne, ad, hn::Mul(eps(3.0f), Dot3(df, an[0], an[1], an[2], hn::Abs(dir[0]), hn::Abs(dir[1]), hn::Abs(dir[2])))),
                     pad, tiny);
      side = hn::IfThenElse(hn::Gt(facing, facingBound), hn::Set(df, 1.0f),
                            hn::IfThenElseZero(hn::Lt(facing, hn::Neg(facingBound)), hn::Set(df, -1.0f)));
      // Beyond the plane: -s n . q > -s n . (v0 - anchor).
      V corner[3], reach[3];
      for (int k = 0; k < 3; ++k) {
        corner[k] = hn::Sub(c[0][k], anchor(k));
        reach[k] = hn::Add(qv[k], hn::Abs(corner[k]));
        planeVector[k] = hn::Neg(hn::Mul(side, nv[k]));
      }
      center = Dot3(df, planeVector[0], planeVector[1], planeVector[2], corner[0], corner[1], corner[2]);
      planeBound = hn::MulAdd(
          hn::MulAdd(ne, hn::Add(hn::Add(reach[0], reach[1]), reach[2]),
                     hn::MulAdd(eps(8.0f), Dot3(df, an[0], an[1], an[2], reach[0], reach[1], reach[2]),
                                hn::Mul(delta, anSum))),
          pad, tiny);
    } else {
      // The light's side: V = n . (v0 - L).
      V a[3], aa[3];
      for (int k = 0; k < 3; ++k) {
        a[k] = hn::Sub(c[0][k], hn::Set(df, light.point[k]));
        aa[k] = hn::Abs(a[k]);
      }
      const auto volume = Dot3(df, nv[0], nv[1], nv[2], a[0], a[1], a[2]);
      const auto volumeBound =
          hn::MulAdd(hn::MulAdd(ne, hn::Add(hn::Add(aa[0], aa[1]), aa[2]), hn::Mul(eps(5.0f), Dot3(df, an[0], an[1], an[2], aa[0], aa[1], aa[2]))),
                     pad, tiny);
      side = hn::IfThenElse(hn::Gt(volume, volumeBound), hn::Set(df, 1.0f),
                            hn::IfThenElseZero(hn::Lt(volume, hn::Neg(volumeBound)), hn::Set(df, -1.0f)));
      for (int k = 0; k < 3; ++k) planeVector[k] = hn::Mul(side, nv[k]);
      center = hn::Abs(volume);
      const auto nq = Dot3(df, an[0], an[1], an[2], qv[0], qv[1], qv[2]);
      planeBound = hn::Add(
          hn::MulAdd(hn::MulAdd(ne, hn::Add(hn::Add(qv[0], qv[1]), qv[2]), hn::MulAdd(eps(5.0f), nq, hn::Mul(delta, anSum))),
                     pad, tiny),
          volumeBound);
    }
    const auto reachOfCenter = hn::Add(hn::Abs(center), planeBound);
    const auto sure = hn::Mul(hn::Add(center, planeBound), pad);
    const auto maybe = hn::NegMulAdd(reachOfCenter, hn::Set(df, 0x1p-20f), hn::Sub(center, planeBound));
    // The most an active ray's computed P . q can be: over the box of q, plus twice the rounding.
    const auto nq = Dot3(df, an[0], an[1], an[2], qv[0], qv[1], qv[2]);
    auto most = hn::Mul(eps(8.0f), nq);
    for (int k = 0; k < 3; ++k)
      most = hn::Add(most, hn::Max(hn::Mul(planeVector[k], hn::Set(df, box[0][k])),
                                   hn::Mul(planeVector[k], hn::Set(df, box[1][k]))));
    uint8_t kept[8] = {};
    hn::StoreMaskBits(df, hn::Not(hn::And(hn::Ne(side, zero), hn::Le(most, maybe))), kept);
    hn::Store(side, df, b.side + i);
    hn::Store(sure, df, b.sure + i);
    hn::Store(maybe, df, b.maybe + i);
    for (int k = 0; k < 3; ++k) hn::Store(planeVector[k], df, b.plane[k] + i);
    hn::Store(id, du, b.id + i);
    for (size_t k = 0; k < n; ++k)
      if (!((kept[0] >> k) & 1)) b.groups[i + k] = 0;
    // The edges.
    for (int j = 0; j < 3; ++j) {
      const int next = (j + 1) % 3;
      V e[3], m[3], g[3], o = zero, boundBase;
      for (int k = 0; k < 3; ++k) e[k] = hn::Sub(c[next][k], c[j][k]);
      if (light.directional) {
        const V d[3] = {hn::Set(df, light.direction[0]), hn::Set(df, light.direction[1]), hn::Set(df, light.direction[2])};
        const V ad[3] = {hn::Abs(d[0]), hn::Abs(d[1]), hn::Abs(d[2])};
        m[0] = hn::Sub(hn::Mul(d[1], e[2]), hn::Mul(d[2], e[1]));
        m[1] = hn::Sub(hn::Mul(d[2], e[0]), hn::Mul(d[0], e[2]));
        m[2] = hn::Sub(hn::Mul(d[0], e[1]), hn::Mul(d[1], e[0]));
        g[0] = hn::Add(hn::Mul(ad[1], hn::Abs(e[2])), hn::Mul(ad[2], hn::Abs(e[1])));
        g[1] = hn::Add(hn::Mul(ad[2], hn::Abs(e[0])), hn::Mul(ad[0], hn::Abs(e[2])));
        g[2] = hn::Add(hn::Mul(ad[0], hn::Abs(e[1])), hn::Mul(ad[1], hn::Abs(e[0])));
        V corner[3], reach[3];
        for (int k = 0; k < 3; ++k) {
          corner[k] = hn::Sub(c[j][k], anchor(k));
          reach[k] = hn::Add(qv[k], hn::Abs(corner[k]));
        }
        o = Dot3(df, m[0], m[1], m[2], corner[0], corner[1], corner[2]);
        boundBase = Dot3(df, g[0], g[1], g[2], reach[0], reach[1], reach[2]);
      } else {
        V a[3];
        for (int k = 0; k < 3; ++k) a[k] = hn::Sub(c[j][k], hn::Set(df, light.point[k]));
        m[0] = hn::Sub(hn::Mul(a[1], e[2]), hn::Mul(a[2], e[1]));
        m[1] = hn::Sub(hn::Mul(a[2], e[0]), hn::Mul(a[0], e[2]));
        m[2] = hn::Sub(hn::Mul(a[0], e[1]), hn::Mul(a[1], e[0]));
        g[0] = hn::Add(hn::Abs(hn::Mul(a[1], e[2])), hn::Abs(hn::Mul(a[2], e[1])));
        g[1] = hn::Add(hn::Abs(hn::Mul(a[2], e[0])), hn::Abs(hn::Mul(a[0], e[2])));
        g[2] = hn::Add(hn::Abs(hn::Mul(a[0], e[1])), hn::Abs(hn::Mul(a[1], e[0])));
        boundBase = Dot3(df, g[0], g[1], g[2], qv[0], qv[1], qv[2]);
      }
      const auto bound =
          hn::MulAdd(hn::MulAdd(eps(12.0f), boundBase, hn::Mul(delta, hn::Add(hn::Add(g[0], g[1]), g[2]))), pad, tiny);
      for (int k = 0; k < 3; ++k) hn::Store(hn::Mul(side, m[k]), df, b.edge[j][k] + i);
      hn::Store(hn::Mul(side, o), df, b.offset[j] + i);
      hn::Store(bound, df, b.bound[j] + i);
    }
  }
  // Sides the bound cannot tell: exactly, and the triangle's values for that side.
  for (uint32_t i = 0; i < b.count; ++i) {
    if (b.side[i] != 0.0f) continue;
    const TriangleBvh::Triangle& t = triangles[b.index[i]];
    const float s = float(exactLightSide(t, light));
    b.side[i] = s;
    if (s == 0.0f) {
      b.groups[i] = 0;
      continue;
    }
    float center = 0.0f;
    for (int k = 0; k < 3; ++k) {
      b.plane[k][i] = (light.directional ? -s : s) * t.normal[k];
      if (light.directional) center += b.plane[k][i] * (t.corner[0][k] - tile.anchor[k]);
    }
    if (light.directional) {
      // The plane's threshold was computed for side 0; recompute it around the right center
      // with the bound unchanged (the bound does not depend on the side).
      const float bound = (b.sure[i] - b.maybe[i]) * 0.5f;
      b.sure[i] = (center + bound) * kPad + bound * 0x1p-20f;
      b.maybe[i] = (center - bound) - (std::abs(center) + bound) * 0x1p-20f;
    }
    for (int j = 0; j < 3; ++j) {
      const int next = (j + 1) % 3;
      float a[3], e[3], m[3];
      for (int k = 0; k < 3; ++k) {
        a[k] = light.directional ? light.direction[k] : t.corner[j][k] - light.point[k];
        e[k] = t.corner[next][k] - t.corner[j][k];
      }
      Cross(a, e, m);
      float o = 0.0f;
      for (int k = 0; k < 3; ++k) {
        b.edge[j][k][i] = s * m[k];
        if (light.directional) o += m[k] * (t.corner[j][k] - tile.anchor[k]);
      }
      b.offset[j][i] = s * o;
    }
  }
}

void TraceShadowTileImpl(const TriangleBvh& bvh, const ShadowLight& light, const ShadowTile& tile,
                         OccluderCache& cache, ShadowTileResult& result) {
  const hn::CappedTag<float, 16> df;
  const hn::RebindToUnsigned<decltype(df)> du;
  const size_t n = hn::Lanes(df);
  const uint32_t vectors = uint32_t((tile.count + n - 1) / n);
  if (tile.count == 0 || bvh.empty()) return;
  const uint32_t groups = tile.groups == 0 ? 1 : tile.groups;
  uint32_t groupFirst[kMaxGroups], groupEnd[kMaxGroups];
  RayBits active;
  for (uint32_t g = 0; g < groups; ++g) {
    groupFirst[g] = tile.groups == 0 ? 0 : tile.groupFirst[g];
    groupEnd[g] = tile.groups == 0 ? tile.count : groupFirst[g] + tile.groupRays[g];
    for (uint32_t w = groupFirst[g] / 64; w * 64 < groupEnd[g]; ++w) {
      const uint32_t from = std::max(groupFirst[g], 64 * w) - 64 * w, to = std::min(groupEnd[g], 64 * w + 64) - 64 * w;
      active.word[w] |= (to - from == 64 ? ~0ull : ((1ull << (to - from)) - 1ull)) << from;
    }
  }

  // The tile's largest |q| per axis, for the bounds (the padding lanes hold 0).
  float q[3];
  for (int k = 0; k < 3; ++k) {
    const float* qk = k == 0 ? tile.qx : k == 1 ? tile.qy : tile.qz;
    auto big = hn::Zero(df);
    for (uint32_t v = 0; v < vectors; ++v) big = hn::Max(big, hn::Abs(hn::Load(df, qk + v * n)));
    q[k] = hn::GetLane(hn::MaxOfLanes(df, big));
  }
  // Each group's frustum.
  ShadowFrustum groupFrustum[kMaxGroups];
  GroupBits liveGroups = 0;
  const auto groupActive = [&](uint32_t g) {
    for (uint32_t v = groupFirst[g] / kGroupAlign; v * kGroupAlign < groupEnd[g]; ++v)
      if (LaneBits(active, v, kGroupAlign) != 0) return true;
    return false;
  };
  const auto fitGroup = [&](uint32_t g) {
    const size_t end = (groupEnd[g] + n - 1) / n * n;
    FitFrustum(tile, active, light, q, groupFirst[g], end, groupFrustum[g]);
  };
  for (uint32_t g = 0; g < groups; ++g) {
    fitGroup(g);
    liveGroups |= GroupBits(1) << g;
  }
  const TriangleBvh::Node* nodes = bvh.nodes();
  const TriangleBvh::Triangle* triangles = bvh.triangles();
  Batch batch;
  // Tests the batch's triangles against the active rays of their groups and empties it; refits
  // the frusta of the groups whose rays they occluded.
  const auto flush = [&] {
    if (batch.count == 0) return;
    // The box of the active rays' q: of their groups' boxes.
    float box[2][3];
    for (int k = 0; k < 3; ++k) {
      box[0][k] = std::numeric_limits<float>::infinity();
      box[1][k] = -box[0][k];
    }
    for (GroupBits bits = liveGroups; bits; bits &= bits - 1) {
      const ShadowFrustum& g = groupFrustum[__builtin_ctz(bits)];
      for (int k = 0; k < 3; ++k) {
        box[0][k] = std::min(box[0][k], g.qLow[k]);
        box[1][k] = std::max(box[1][k], g.qHigh[k]);
      }
    }
    SetUpBatch(batch, triangles, light, tile, box, q);
    GroupBits occludedGroups = 0;
    // The vectors with active rays and their lanes, group by group: group g's are entries
    // [liveBegin[g], liveEnd[g]).
    uint32_t live[kTileRays / 4];
    uint8_t liveBits[kTileRays / 4][8];
    uint32_t liveBegin[kMaxGroups], liveEnd[kMaxGroups];
    uint32_t liveCount = 0;
    const auto listLive = [&] {
      liveCount = 0;
      for (uint32_t g = 0; g < groups; ++g) {
        liveBegin[g] = liveCount;
        for (uint32_t v = groupFirst[g] / uint32_t(n); v * n < groupEnd[g]; ++v) {
          const uint64_t lanes = LaneBits(active, v, n);
          if (lanes == 0) continue;
          std::memcpy(liveBits[liveCount], &lanes, 8);
          live[liveCount++] = v;
        }
        liveEnd[g] = liveCount;
      }
    };
    listLive();
    for (uint32_t c = 0; c < batch.count && liveCount > 0; ++c) {
      const GroupBits tested = batch.groups[c];
      if (!tested) continue;
      const auto n0 = hn::Set(df, batch.plane[0][c]), n1 = hn::Set(df, batch.plane[1][c]);
      const auto n2 = hn::Set(df, batch.plane[2][c]);
      const auto sure = hn::Set(df, batch.sure[c]), possible = hn::Set(df, batch.maybe[c]);
      const auto id = hn::Set(du, batch.id[c]);
      const auto m00 = hn::Set(df, batch.edge[0][0][c]), m01 = hn::Set(df, batch.edge[0][1][c]);
      const auto m02 = hn::Set(df, batch.edge[0][2][c]), m10 = hn::Set(df, batch.edge[1][0][c]);
      const auto m11 = hn::Set(df, batch.edge[1][1][c]), m12 = hn::Set(df, batch.edge[1][2][c]);
      const auto m20 = hn::Set(df, batch.edge[2][0][c]), m21 = hn::Set(df, batch.edge[2][1][c]);
      const auto m22 = hn::Set(df, batch.edge[2][2][c]);
      const auto b0 = hn::Set(df, batch.bound[0][c]), b1 = hn::Set(df, batch.bound[1][c]);
      const auto b2 = hn::Set(df, batch.bound[2][c]);
      const auto o0 = hn::Neg(hn::Set(df, batch.offset[0][c])), o1 = hn::Neg(hn::Set(df, batch.offset[1][c]));
      const auto o2 = hn::Neg(hn::Set(df, batch.offset[2][c]));
      bool changed = false;
      for (GroupBits bits = tested; bits; bits &= bits - 1) {
        const uint32_t g = uint32_t(__builtin_ctz(bits));
        for (uint32_t l = liveBegin[g]; l < liveEnd[g]; ++l) {
          const uint32_t v = live[l];
          const auto qx = hn::Load(df, tile.qx + v * n), qy = hn::Load(df, tile.qy + v * n);
          const auto qz = hn::Load(df, tile.qz + v * n);
          const auto along = hn::MulAdd(n0, qx, hn::MulAdd(n1, qy, hn::Mul(n2, qz)));
          const auto e0 = hn::MulAdd(m00, qx, hn::MulAdd(m01, qy, hn::MulAdd(m02, qz, o0)));
          const auto e1 = hn::MulAdd(m10, qx, hn::MulAdd(m11, qy, hn::MulAdd(m12, qz, o1)));
          const auto e2 = hn::MulAdd(m20, qx, hn::MulAdd(m21, qy, hn::MulAdd(m22, qz, o2)));
          const auto other = hn::RebindMask(df, hn::Ne(hn::Load(du, tile.own + v * n), id));
          const auto beyond = hn::And(hn::And(hn::LoadMaskBits(df, liveBits[l]), other), hn::Gt(along, possible));
          const auto maybeInside =
              hn::And(hn::And(hn::Ge(e0, hn::Neg(b0)), hn::Ge(e1, hn::Neg(b1))), hn::Ge(e2, hn::Neg(b2)));
          const auto maybe = hn::And(beyond, maybeInside);
          if (hn::AllFalse(df, maybe)) continue;
          const auto sureInside = hn::And(hn::And(hn::Ge(e0, b0), hn::Ge(e1, b1)), hn::Ge(e2, b2));
          const auto occluded = hn::And(maybe, hn::And(sureInside, hn::Gt(along, sure)));
          const auto undecided = hn::AndNot(occluded, maybe);
          uint8_t occludedBytes[8] = {}, undecidedBytes[8] = {};
          hn::StoreMaskBits(df, occluded, occludedBytes);
          hn::StoreMaskBits(df, undecided, undecidedBytes);
          uint64_t occludedBits = 0, undecidedBits = 0;
          std::memcpy(&occludedBits, occludedBytes, 8);
          std::memcpy(&undecidedBits, undecidedBytes, 8);
          if (occludedBits) {
            OrLaneBits(result.occluded, v, n, occludedBits);
            ClearLaneBits(active, v, n, occludedBits);
            if (!occludedGroups) cache.remember(batch.index[c]);
            occludedGroups |= GroupBits(1) << g;
            changed = true;
          }
          while (undecidedBits) {
            const uint32_t ray = uint32_t(v * n) + uint32_t(__builtin_ctzll(undecidedBits));
            undecidedBits &= undecidedBits - 1;
            result.undecided.set(ray);
            if (result.pairCount < kMaxPairs) {
              result.pairRay[result.pairCount] = uint8_t(ray);
              result.pairTriangle[result.pairCount] = batch.id[c];
              ++result.pairCount;
            } else {
              result.overflow.set(ray);
            }
          }
        }
      }
      if (changed) listLive();
    }
    batch.count = 0;
    if (occludedGroups && active.any()) {
      for (GroupBits bits = occludedGroups; bits; bits &= bits - 1) {
        const uint32_t g = uint32_t(__builtin_ctz(bits));
        if (groupActive(g))
          fitGroup(g);
        else
          liveGroups &= ~(GroupBits(1) << g);
      }
    }
  };

  // The occluders of the tiles before first: most tiles are shadowed by them too.
  for (uint32_t c = 0; c < cache.count; ++c) {
    batch.groups[batch.count] = liveGroups;
    batch.index[batch.count++] = cache.triangle[c];
  }
  flush();

  uint32_t stack[TriangleBvh::kWidth * TriangleBvh::kMaxDepth];
  GroupBits stackGroups[TriangleBvh::kWidth * TriangleBvh::kMaxDepth];
  uint32_t top = 0;
  stack[top] = 0;
  stackGroups[top++] = liveGroups;
  while (top > 0 && active.any()) {
    --top;
    const uint32_t ref = stack[top];
    const GroupBits visiting = stackGroups[top] & liveGroups;
    if (!visiting) continue;
    if (!TriangleBvh::isLeaf(ref)) {
      ++result.nodesVisited;
      const TriangleBvh::Node& node = nodes[ref];
      // Per child the groups whose frustum meets its box, and the least entry parameter of theirs.
      GroupBits childGroups[TriangleBvh::kWidth] = {};
      float nearest[TriangleBvh::kWidth];
      uint32_t bits = 0;
      for (GroupBits g = visiting; g; g &= g - 1) {
        const uint32_t group = uint32_t(__builtin_ctz(g));
        alignas(64) float entry[TriangleBvh::kWidth];
        for (uint32_t hit = FrustumChildren(node, groupFrustum[group], entry); hit; hit &= hit - 1) {
          const uint32_t c = uint32_t(__builtin_ctz(hit));
          nearest[c] = childGroups[c] ? std::min(nearest[c], entry[c]) : entry[c];
          childGroups[c] |= GroupBits(1) << group;
          bits |= 1u << c;
        }
      }
      // The hit children go on the stack nearest to the light last, so that it is taken first.
      uint32_t order[TriangleBvh::kWidth];
      uint32_t hits = 0;
      while (bits) {
        const uint32_t c = uint32_t(__builtin_ctz(bits));
        bits &= bits - 1;
        uint32_t k = hits++;
        while (k > 0 && nearest[order[k - 1]] < nearest[c]) order[k] = order[k - 1], --k;
        order[k] = c;
      }
      for (uint32_t k = 0; k < hits; ++k) {
        const uint32_t child = node.child[order[k]];
        stackGroups[top] = childGroups[order[k]];
        stack[top++] = child;
        if (TriangleBvh::isLeaf(child)) {
          const char* address = reinterpret_cast<const char*>(triangles + TriangleBvh::leafFirst(child));
          for (uint32_t line = 0; line < TriangleBvh::leafSize(child); ++line) __builtin_prefetch(address + 64 * line);
        } else {
          const char* address = reinterpret_cast<const char*>(nodes + child);
          for (uint32_t line = 0; line < sizeof(TriangleBvh::Node); line += 64) __builtin_prefetch(address + line);
        }
      }
      continue;
    }
    ++result.leavesVisited;
    const uint32_t first = TriangleBvh::leafFirst(ref), size = TriangleBvh::leafSize(ref);
    for (uint32_t t = first; t < first + size; ++t) {
      batch.groups[batch.count] = visiting;
      batch.index[batch.count++] = t;
    }
    if (batch.count >= kFlushAt) flush();
  }
  if (active.any()) flush();
  // An occluded ray needs no decision on its undecided pairs.
  for (uint32_t w = 0; w < kWords; ++w) {
    result.undecided.word[w] &= ~result.occluded.word[w];
    result.overflow.word[w] &= ~result.occluded.word[w];
  }
}

void GatherShadowTileImpl(const glm::vec3* position, const uint32_t* triangle, uint32_t width, uint32_t height,
                          uint32_t x0, uint32_t y0, const ShadowLight& light, const uint32_t* duplicateClass,
                          ShadowTile& tile, uint32_t* pixel) {
  constexpr uint32_t kSide = kTileSide;
  // Room for the whole stores past the last ray.
  static_assert(kSide * kSide + kSide <= kTileRays);
  const hn::CappedTag<float, kSide> df;
  const hn::RebindToUnsigned<decltype(df)> du;
  const size_t n = hn::Lanes(df);
  const uint32_t rows = std::min(kSide, height - y0), columns = std::min(kSide, width - x0);
  // Most tiles of a small object's view see only background: those end here.
  {
    const auto noHit = hn::Set(du, GBuffer::kNoHit);
    bool surface = false;
    for (uint32_t row = 0; row < rows && !surface; ++row) {
      const uint32_t* ids = triangle + size_t(y0 + row) * width + x0;
      uint32_t c = 0;
      for (; c + n <= columns; c += uint32_t(n)) surface |= !hn::AllTrue(du, hn::Eq(hn::LoadU(du, ids + c), noHit));
      for (; c < columns; ++c) surface |= ids[c] != GBuffer::kNoHit;
    }
    if (!surface) {
      tile.count = 0;
      return;
    }
  }
  // A directional light's anchor is the first sample: found first.
  float anchor[3] = {light.point[0], light.point[1], light.point[2]};
  if (light.directional) {
    bool found = false;
    for (uint32_t row = y0; row < std::min(y0 + kSide, height) && !found; ++row)
      for (uint32_t x = x0; x < std::min(x0 + kSide, width) && !found; ++x) {
        const size_t i = size_t(row) * width + x;
        if (triangle[i] == GBuffer::kNoHit) continue;
        anchor[0] = position[i].x, anchor[1] = position[i].y, anchor[2] = position[i].z;
        found = true;
      }
  }
  for (int k = 0; k < 3; ++k) tile.anchor[k] = anchor[k];
  const auto lx = hn::Set(df, anchor[0]), ly = hn::Set(df, anchor[1]), lz = hn::Set(df, anchor[2]);
  const auto noHit = hn::Set(du, GBuffer::kNoHit);
  auto biggest = hn::Zero(df);
  uint32_t count = 0;
  for (uint32_t row = 0; row < rows; ++row) {
    const size_t first = size_t(y0 + row) * width + x0;
    for (uint32_t c = 0; c < columns; c += uint32_t(n)) {
      const uint32_t lanes = std::min(uint32_t(n), columns - c);
      hn::Vec<decltype(df)> x, y, z;
      hn::Vec<decltype(du)> ids;
      if (lanes == n) {
        hn::LoadInterleaved3(df, &position[first + c].x, x, y, z);
        ids = hn::LoadU(du, triangle + first + c);
      } else {
        alignas(64) float bx[kSide] = {}, by[kSide] = {}, bz[kSide] = {};
        alignas(64) uint32_t bi[kSide];
        for (uint32_t k = 0; k < kSide; ++k) bi[k] = GBuffer::kNoHit;
        for (uint32_t k = 0; k < lanes; ++k) {
          const glm::vec3& p = position[first + c + k];
          bx[k] = p.x, by[k] = p.y, bz[k] = p.z, bi[k] = triangle[first + c + k];
        }
        x = hn::Load(df, bx), y = hn::Load(df, by), z = hn::Load(df, bz), ids = hn::Load(du, bi);
      }
      const auto surface = hn::Ne(ids, noHit);
      const auto surfaceF = hn::RebindMask(df, surface);
      biggest = hn::Max(biggest, hn::IfThenElseZero(surfaceF, hn::Max(hn::Abs(x), hn::Max(hn::Abs(y), hn::Abs(z)))));
      const auto classes = hn::GatherIndex(du, duplicateClass, hn::BitCast(hn::RebindToSigned<decltype(du)>(),
                                                                           hn::IfThenElseZero(surface, ids)));
      // Iota(du, 0) is a constant: Iota of a variable start is built in memory lane by lane, and
      // its vector load then waits for those stores.
      const auto index = hn::Add(hn::Iota(du, 0), hn::Set(du, uint32_t(first + c)));
      // Compress and a whole store (the arrays have room past the tile's rays): a compressing store
      // to memory is slow on some CPUs (AMD Zen 4).
      hn::StoreU(hn::Compress(hn::Sub(x, lx), surfaceF), df, tile.qx + count);
      hn::StoreU(hn::Compress(hn::Sub(y, ly), surfaceF), df, tile.qy + count);
      hn::StoreU(hn::Compress(hn::Sub(z, lz), surfaceF), df, tile.qz + count);
      hn::StoreU(hn::Compress(classes, surface), du, tile.own + count);
      hn::StoreU(hn::Compress(index, surface), du, pixel + count);
      count += uint32_t(hn::CountTrue(du, surface));
    }
  }
  tile.count = count;
  for (uint32_t i = count; i < ((count + 15u) & ~15u); ++i) {
    tile.qx[i] = tile.qy[i] = tile.qz[i] = 0.0f;
    tile.own[i] = TriangleBvh::kNoTriangle;
  }
  const float most = hn::GetLane(hn::MaxOfLanes(df, biggest));
  tile.sampleError = sampleUlp(glm::vec3(most, 0.0f, 0.0f));
}

}  // namespace sombra::tile_kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace sombra::tile_kernels {

HWY_EXPORT(TraceShadowTileImpl);
HWY_EXPORT(GatherShadowTileImpl);

void gatherShadowTile(const glm::vec3* position, const uint32_t* triangle, uint32_t width, uint32_t height,
                      uint32_t x0, uint32_t y0, const ShadowLight& light, const uint32_t* duplicateClass,
                      ShadowTile& tile, uint32_t* pixel) {
  HWY_DYNAMIC_DISPATCH(GatherShadowTileImpl)(position, triangle, width, height, x0, y0, light, duplicateClass, tile,
                                             pixel);
}

void traceShadowTile(const TriangleBvh& bvh, const ShadowLight& light, const ShadowTile& tile,
                     OccluderCache& cache, ShadowTileResult& result) {
  HWY_DYNAMIC_DISPATCH(TraceShadowTileImpl)(bvh, light, tile, cache, result);
}

}  // namespace sombra::tile_kernels
#endif
