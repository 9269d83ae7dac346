// Shadow rays of a tile towards a point light, traced through a TriangleBvh by the tile's frustum
// (Google Highway, dynamic dispatch).
//
// Frustum: every segment from an exact sample to the light L lies in
//   F = { L + t d : t in [0, 1], d in the box [dLow, dHigh] },
// the box of the active rays' float directions q = float(sample - L), widened by their rounding
// and by the samples' error. For a fixed t the points of F form the box L + t [dLow, dHigh], so a
// node's box B meets F iff some t in [0, 1] has, on every axis k,
//   L_k + t dLow_k <= B.upper_k  and  L_k + t dHigh_k >= B.lower_k,
// two half-lines in t per axis (dLow_k, dHigh_k are never 0). The computed bounds of t carry a
// relative error below 3.1 float epsilons (one subtraction, one reciprocal, one product); a box
// is culled only when its interval is empty by more than kCullSlack relative, so no box meeting F
// is culled. The box is refitted to the rays still active after every leaf that occluded some.
//
// Leaf test, for triangle T with corners v0 v1 v2, A_j = v_j - L, edges E_j = v_(j+1) - v_j and
// normal n = E_0 x (v2 - v0):
//   V = n . A_0 = det(A_0, A_1, A_2),  e_j = (A_j x E_j) . (p - L) = det(A_j, A_(j+1), p - L),
//   det(v0 - p, v1 - p, v2 - p) = V - n . (p - L),  n . (p - L) = e_0 + e_1 + e_2.
// With s = sign(V) (exact, CGAL where V is within its bound of 0; s = 0: L lies in T's plane and
// T never occludes):
//   the sample and L are strictly on opposite sides of T's plane  iff  s n . (p - L) > |V|,
//   the segment meets T's plane inside the closed triangle        iff  s e_j >= 0 for every j.
// Bounds, with Q the tile's largest |q| per axis and delta the samples' error per coordinate:
//   V:        |n_err| |A_0|_1 + 5 eps |n| . |A_0|              (stored normal error, A_0 and dot)
//   n . q:    |n_err| |Q|_1 + 5 eps |n| . Q + 1.01 delta |n|_1
//   e_j:      12 eps M_j . Q + 1.01 delta |M_j|_1, M_j = |A_j| x |E_j| with the two products of
//             each component added: 4.1 eps M_j for the rounded cross product of the rounded A_j
//             and E_j, eps |m_j| Q for the rounded q, 3 eps M_j . Q for the dot product.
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
constexpr float kCullSlack = 0x1p-20f;
constexpr float kPad = 1.0f + 0x1p-20f;
constexpr float kTiny = 1e-30f;  // above the flush-to-zero range, below any length that matters


struct ShadowFrustum {
  float light[3];
  float qLow[3], qHigh[3];  // the box of the active rays' q, not widened
  float invLow[3], invHigh[3];  // 1 / dLow_k, 1 / dHigh_k
  bool lowPositive[3], highPositive[3];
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
    auto upper = hn::Set(dc, 1.0f);
    for (int k = 0; k < 3; ++k) {
      const auto origin = hn::Set(dc, f.light[k]);
      const auto toUpper = hn::Mul(hn::Sub(hn::Load(dc, node.upper[k] + c), origin), hn::Set(dc, f.invLow[k]));
      const auto toLower = hn::Mul(hn::Sub(hn::Load(dc, node.lower[k] + c), origin), hn::Set(dc, f.invHigh[k]));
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

// The frustum of the rays in `active`.
HWY_INLINE void FitFrustum(const ShadowTile& tile, const RayBits& active, const float* light, const float* q,
                           ShadowFrustum& f) {
  const hn::CappedTag<float, 16> df;
  const size_t n = hn::Lanes(df);
  const size_t vectors = (tile.count + n - 1) / n;
  const float* axes[3] = {tile.qx, tile.qy, tile.qz};
  auto lo0 = hn::Set(df, std::numeric_limits<float>::infinity()), lo1 = lo0, lo2 = lo0;
  auto hi0 = hn::Neg(lo0), hi1 = hi0, hi2 = hi0;
  for (size_t v = 0; v < vectors; ++v) {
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
    f.light[k] = light[k];
    f.qLow[k] = lows[k];
    f.qHigh[k] = highs[k];
    const float widen = 2.0f * kEps * q[k] + tile.sampleError + kTiny;
    float lo = lows[k] - widen, hi = highs[k] + widen;
    if (lo == 0.0f) lo = -kTiny;
    if (hi == 0.0f) hi = kTiny;
    f.invLow[k] = 1.0f / lo;
    f.invHigh[k] = 1.0f / hi;
    f.lowPositive[k] = lo > 0.0f;
    f.highPositive[k] = hi > 0.0f;
  }
}

// Candidate triangles, set up a vector of them at a time: per triangle the light's side of its
// plane s (0: the bound cannot tell; exactLightSide() then decides), the thresholds that s n . q
// must exceed for the sample to be surely and possibly beyond the plane, s n, the edge functions'
// s m_j and their bounds; `live` 0 where no active ray's computed s n . q can exceed the second
// threshold (over the box of their q, plus twice the dot product's rounding) or L lies in the
// plane.
constexpr uint32_t kBatch = 32;  // a multiple of every vector's lane count
constexpr uint32_t kFlushAt = 16;

struct Batch {
  uint32_t count = 0;
  alignas(64) uint32_t index[kBatch];  // into TriangleBvh::triangles()
  alignas(64) float side[kBatch];
  alignas(64) float sure[kBatch];
  alignas(64) float maybe[kBatch];
  alignas(64) float normal[3][kBatch];
  alignas(64) float edge[3][3][kBatch];
  alignas(64) float bound[3][kBatch];
  alignas(64) uint32_t id[kBatch];
  alignas(64) uint8_t live[kBatch];
};

void SetUpBatch(Batch& b, const TriangleBvh::Triangle* triangles, const ShadowFrustum& f, const float* q,
                float sampleError) {
  const hn::CappedTag<float, 16> df;
  const hn::RebindToUnsigned<decltype(df)> du;
  const hn::RebindToSigned<decltype(df)> di;
  const size_t n = hn::Lanes(df);
  const float* base = reinterpret_cast<const float*>(triangles);
  const uint32_t* baseBits = reinterpret_cast<const uint32_t*>(triangles);
  static_assert(sizeof(TriangleBvh::Triangle) == 16 * sizeof(float));
  for (uint32_t i = b.count; i < ((b.count + uint32_t(n) - 1) / uint32_t(n)) * uint32_t(n); ++i) b.index[i] = 0;
  const auto pad = hn::Set(df, kPad), tiny = hn::Set(df, kTiny), eps5 = hn::Set(df, 5.0f * kEps);
  const auto q0 = hn::Set(df, q[0]), q1 = hn::Set(df, q[1]), q2 = hn::Set(df, q[2]);
  const auto qSum = hn::Set(df, q[0] + q[1] + q[2]);
  const auto delta = hn::Set(df, 1.01f * sampleError);
  const auto light = [&](int k) { return hn::Set(df, f.light[k]); };
  for (uint32_t i = 0; i < b.count; i += uint32_t(n)) {
    const auto offset = hn::BitCast(di, hn::ShiftLeft<4>(hn::Load(du, b.index + i)));
    hn::Vec<decltype(df)> c[3][3];
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[j][k] = hn::GatherIndex(df, base + 3 * j + k, offset);
    const auto id = hn::GatherIndex(du, baseBits + 9, offset);
    const auto nx = hn::GatherIndex(df, base + 10, offset), ny = hn::GatherIndex(df, base + 11, offset);
    const auto nz = hn::GatherIndex(df, base + 12, offset), ne = hn::GatherIndex(df, base + 13, offset);
    // The plane.
    const auto ax = hn::Sub(c[0][0], light(0)), ay = hn::Sub(c[0][1], light(1)), az = hn::Sub(c[0][2], light(2));
    const auto anx = hn::Abs(nx), any = hn::Abs(ny), anz = hn::Abs(nz);
    const auto aax = hn::Abs(ax), aay = hn::Abs(ay), aaz = hn::Abs(az);
    const auto volume = hn::MulAdd(nx, ax, hn::MulAdd(ny, ay, hn::Mul(nz, az)));
    const auto volumeBound = hn::MulAdd(
        hn::MulAdd(ne, hn::Add(hn::Add(aax, aay), aaz), hn::Mul(eps5, hn::MulAdd(anx, aax, hn::MulAdd(any, aay, hn::Mul(anz, aaz))))),
        pad, tiny);
    const auto nq = hn::MulAdd(anx, q0, hn::MulAdd(any, q1, hn::Mul(anz, q2)));
    const auto planeBound =
        hn::MulAdd(hn::MulAdd(ne, qSum, hn::MulAdd(eps5, nq, hn::Mul(delta, hn::Add(hn::Add(anx, any), anz)))), pad, tiny);
    const auto absVolume = hn::Abs(volume);
    const auto reach = hn::Add(hn::Add(absVolume, volumeBound), planeBound);
    const auto side = hn::IfThenElse(hn::Gt(volume, volumeBound), hn::Set(df, 1.0f),
                                     hn::IfThenElseZero(hn::Lt(volume, hn::Neg(volumeBound)), hn::Set(df, -1.0f)));
    const auto maybe = hn::NegMulAdd(reach, hn::Set(df, 0x1p-20f), hn::Sub(hn::Sub(absVolume, volumeBound), planeBound));
    const auto sx = hn::Mul(side, nx), sy = hn::Mul(side, ny), sz = hn::Mul(side, nz);
    const auto most = hn::Add(
        hn::Add(hn::Max(hn::Mul(sx, hn::Set(df, f.qLow[0])), hn::Mul(sx, hn::Set(df, f.qHigh[0]))),
                hn::Max(hn::Mul(sy, hn::Set(df, f.qLow[1])), hn::Mul(sy, hn::Set(df, f.qHigh[1])))),
        hn::MulAdd(hn::Set(df, 8.0f * kEps), nq,
                   hn::Max(hn::Mul(sz, hn::Set(df, f.qLow[2])), hn::Mul(sz, hn::Set(df, f.qHigh[2])))));
    const auto skip = hn::And(hn::Ne(side, hn::Zero(df)), hn::Le(most, maybe));
    hn::Store(side, df, b.side + i);
    hn::Store(hn::Mul(reach, pad), df, b.sure + i);
    hn::Store(maybe, df, b.maybe + i);
    hn::Store(sx, df, b.normal[0] + i);
    hn::Store(sy, df, b.normal[1] + i);
    hn::Store(sz, df, b.normal[2] + i);
    hn::Store(id, du, b.id + i);
    alignas(64) float skipped[16];
    hn::Store(hn::IfThenElseZero(skip, hn::Set(df, 1.0f)), df, skipped);
    for (size_t k = 0; k < n; ++k) b.live[i + k] = skipped[k] == 0.0f;
    // The edges.
    for (int j = 0; j < 3; ++j) {
      const int next = (j + 1) % 3;
      hn::Vec<decltype(df)> a[3], e[3];
      for (int k = 0; k < 3; ++k) a[k] = hn::Sub(c[j][k], light(k)), e[k] = hn::Sub(c[next][k], c[j][k]);
      const auto m0 = hn::Sub(hn::Mul(a[1], e[2]), hn::Mul(a[2], e[1]));
      const auto m1 = hn::Sub(hn::Mul(a[2], e[0]), hn::Mul(a[0], e[2]));
      const auto m2 = hn::Sub(hn::Mul(a[0], e[1]), hn::Mul(a[1], e[0]));
      const auto g0 = hn::Add(hn::Abs(hn::Mul(a[1], e[2])), hn::Abs(hn::Mul(a[2], e[1])));
      const auto g1 = hn::Add(hn::Abs(hn::Mul(a[2], e[0])), hn::Abs(hn::Mul(a[0], e[2])));
      const auto g2 = hn::Add(hn::Abs(hn::Mul(a[0], e[1])), hn::Abs(hn::Mul(a[1], e[0])));
      const auto mq = hn::MulAdd(g0, q0, hn::MulAdd(g1, q1, hn::Mul(g2, q2)));
      const auto bound = hn::MulAdd(
          hn::MulAdd(hn::Set(df, 12.0f * kEps), mq, hn::Mul(delta, hn::Add(hn::Add(g0, g1), g2))), pad, tiny);
      hn::Store(hn::Mul(side, m0), df, b.edge[j][0] + i);
      hn::Store(hn::Mul(side, m1), df, b.edge[j][1] + i);
      hn::Store(hn::Mul(side, m2), df, b.edge[j][2] + i);
      hn::Store(bound, df, b.bound[j] + i);
    }
  }
  // Sides the bound cannot tell: exactly.
  for (uint32_t i = 0; i < b.count; ++i) {
    if (b.side[i] != 0.0f) continue;
    const float s = float(exactLightSide(triangles[b.index[i]], glm::vec3(f.light[0], f.light[1], f.light[2])));
    b.side[i] = s;
    b.live[i] = s != 0.0f;
    if (s == 0.0f) continue;
    const TriangleBvh::Triangle& t = triangles[b.index[i]];
    for (int k = 0; k < 3; ++k) b.normal[k][i] = s * t.normal[k];
    for (int j = 0; j < 3; ++j) {
      const int next = (j + 1) % 3;
      float a[3], e[3], m[3];
      for (int k = 0; k < 3; ++k) a[k] = t.corner[j][k] - f.light[k], e[k] = t.corner[next][k] - t.corner[j][k];
      Cross(a, e, m);
      for (int k = 0; k < 3; ++k) b.edge[j][k][i] = s * m[k];
    }
  }
}

void TraceShadowTileImpl(const TriangleBvh& bvh, const float* lightIn, const ShadowTile& tile,
                         OccluderCache& cache, ShadowTileResult& result) {
  const hn::CappedTag<float, 16> df;
  const hn::RebindToUnsigned<decltype(df)> du;
  const size_t n = hn::Lanes(df);
  const uint32_t vectors = uint32_t((tile.count + n - 1) / n);
  if (tile.count == 0 || bvh.empty()) return;
  RayBits active;
  for (uint32_t i = 0; i < tile.count; ++i) active.set(i);

  // The tile's largest |q| per axis, for the bounds.
  float q[3];
  for (int k = 0; k < 3; ++k) {
    const float* qk = k == 0 ? tile.qx : k == 1 ? tile.qy : tile.qz;
    float big = 0.0f;
    for (uint32_t i = 0; i < tile.count; ++i) big = std::max(big, std::abs(qk[i]));
    q[k] = big;
  }
  ShadowFrustum f;
  FitFrustum(tile, active, lightIn, q, f);
  const TriangleBvh::Node* nodes = bvh.nodes();
  const TriangleBvh::Triangle* triangles = bvh.triangles();
  Batch batch;
  // Tests the batch's triangles against the active rays and empties it; refits the frustum if
  // they occluded some.
  const auto flush = [&] {
    if (batch.count == 0) return;
    SetUpBatch(batch, triangles, f, q, tile.sampleError);
    bool occludedHere = false;
    // The vectors with active rays, and their lanes.
    uint32_t live[kTileRays / 4];
    uint8_t liveBits[kTileRays / 4][8];
    uint32_t liveCount = 0;
    const auto listLive = [&] {
      liveCount = 0;
      for (uint32_t v = 0; v < vectors; ++v) {
        const uint64_t lanes = LaneBits(active, v, n);
        if (lanes == 0) continue;
        std::memcpy(liveBits[liveCount], &lanes, 8);
        live[liveCount++] = v;
      }
    };
    listLive();
    for (uint32_t c = 0; c < batch.count && liveCount > 0; ++c) {
      if (!batch.live[c]) continue;
      const auto n0 = hn::Set(df, batch.normal[0][c]), n1 = hn::Set(df, batch.normal[1][c]);
      const auto n2 = hn::Set(df, batch.normal[2][c]);
      const auto sure = hn::Set(df, batch.sure[c]), possible = hn::Set(df, batch.maybe[c]);
      const auto id = hn::Set(du, batch.id[c]);
      const auto m00 = hn::Set(df, batch.edge[0][0][c]), m01 = hn::Set(df, batch.edge[0][1][c]);
      const auto m02 = hn::Set(df, batch.edge[0][2][c]), m10 = hn::Set(df, batch.edge[1][0][c]);
      const auto m11 = hn::Set(df, batch.edge[1][1][c]), m12 = hn::Set(df, batch.edge[1][2][c]);
      const auto m20 = hn::Set(df, batch.edge[2][0][c]), m21 = hn::Set(df, batch.edge[2][1][c]);
      const auto m22 = hn::Set(df, batch.edge[2][2][c]);
      const auto b0 = hn::Set(df, batch.bound[0][c]), b1 = hn::Set(df, batch.bound[1][c]);
      const auto b2 = hn::Set(df, batch.bound[2][c]);
      bool changed = false;
      for (uint32_t l = 0; l < liveCount; ++l) {
        const uint32_t v = live[l];
        const auto qx = hn::Load(df, tile.qx + v * n), qy = hn::Load(df, tile.qy + v * n);
        const auto qz = hn::Load(df, tile.qz + v * n);
        const auto along = hn::MulAdd(n0, qx, hn::MulAdd(n1, qy, hn::Mul(n2, qz)));
        const auto e0 = hn::MulAdd(m00, qx, hn::MulAdd(m01, qy, hn::Mul(m02, qz)));
        const auto e1 = hn::MulAdd(m10, qx, hn::MulAdd(m11, qy, hn::Mul(m12, qz)));
        const auto e2 = hn::MulAdd(m20, qx, hn::MulAdd(m21, qy, hn::Mul(m22, qz)));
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
          if (!occludedHere) cache.remember(batch.index[c]);
          occludedHere = true;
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
      if (changed) listLive();
    }
    batch.count = 0;
    if (occludedHere && active.any()) FitFrustum(tile, active, lightIn, q, f);
  };

  // The occluders of the tiles before first: most tiles are shadowed by them too.
  for (uint32_t c = 0; c < cache.count; ++c) batch.index[batch.count++] = cache.triangle[c];
  flush();

  uint32_t stack[TriangleBvh::kWidth * TriangleBvh::kMaxDepth];
  uint32_t top = 0;
  stack[top++] = 0;
  while (top > 0 && active.any()) {
    const uint32_t ref = stack[--top];
    if (!TriangleBvh::isLeaf(ref)) {
      ++result.nodesVisited;
      const TriangleBvh::Node& node = nodes[ref];
      alignas(64) float entry[TriangleBvh::kWidth];
      uint32_t bits = FrustumChildren(node, f, entry);
      // The hit children go on the stack nearest to the light last, so that it is taken first.
      uint32_t order[TriangleBvh::kWidth];
      uint32_t hits = 0;
      while (bits) {
        const uint32_t c = uint32_t(__builtin_ctz(bits));
        bits &= bits - 1;
        uint32_t k = hits++;
        while (k > 0 && entry[order[k - 1]] < entry[c]) order[k] = order[k - 1], --k;
        order[k] = c;
      }
      for (uint32_t k = 0; k < hits; ++k) {
        const uint32_t child = node.child[order[k]];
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
    for (uint32_t t = first; t < first + size; ++t) batch.index[batch.count++] = t;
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
                          uint32_t x0, uint32_t y0, const float* light, const uint32_t* duplicateClass,
                          ShadowTile& tile, uint32_t* pixel) {
  constexpr uint32_t kSide = 8;
  const hn::CappedTag<float, kSide> df;
  const hn::RebindToUnsigned<decltype(df)> du;
  const size_t n = hn::Lanes(df);
  const auto lx = hn::Set(df, light[0]), ly = hn::Set(df, light[1]), lz = hn::Set(df, light[2]);
  const auto noHit = hn::Set(du, GBuffer::kNoHit);
  auto biggest = hn::Zero(df);
  uint32_t count = 0;
  const uint32_t rows = std::min(kSide, height - y0), columns = std::min(kSide, width - x0);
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
      const auto index = hn::Iota(du, uint32_t(first + c));
      hn::CompressStore(hn::Sub(x, lx), surfaceF, df, tile.qx + count);
      hn::CompressStore(hn::Sub(y, ly), surfaceF, df, tile.qy + count);
      hn::CompressStore(hn::Sub(z, lz), surfaceF, df, tile.qz + count);
      hn::CompressStore(classes, surface, du, tile.own + count);
      count += uint32_t(hn::CompressStore(index, surface, du, pixel + count));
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
                      uint32_t x0, uint32_t y0, const glm::vec3& light, const uint32_t* duplicateClass,
                      ShadowTile& tile, uint32_t* pixel) {
  const float l[3] = {light.x, light.y, light.z};
  HWY_DYNAMIC_DISPATCH(GatherShadowTileImpl)(position, triangle, width, height, x0, y0, l, duplicateClass, tile, pixel);
}

void traceShadowTile(const TriangleBvh& bvh, const glm::vec3& light, const ShadowTile& tile,
                     OccluderCache& cache, ShadowTileResult& result) {
  const float l[3] = {light.x, light.y, light.z};
  HWY_DYNAMIC_DISPATCH(TraceShadowTileImpl)(bvh, l, tile, cache, result);
}

}  // namespace sombra::tile_kernels
#endif
