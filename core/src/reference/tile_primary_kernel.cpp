// The G-buffer of a tile of 8x8 pixels: its primary rays from the camera C traced through a
// TriangleBvh by the tile's frustum, nearest first, and the hit samples written (Google Highway,
// dynamic dispatch).
//
// Frustum: the rays C + t d, t in [0, tMax], d in the box of the tile's directions; a node's box
// is tested as in tile_shadow_kernel.cpp, tMax the largest hit parameter found so far (each
// ray's hit can only come closer). Where the last tile visited many leaves (triangles smaller
// than a tile, as the dragon's), the boxes are also tested against the four side planes of the
// tile's pyramid, which the box of directions bounds loosely: a quarter fewer leaves there.
//
// Leaf test for triangle T (corners v_j, stored normal n): with V = n . (v0 - C) and s = sign(V),
// the ray d meets the closed triangle iff s e_j >= 0 for the three edge functions e_j = m_j . d,
// m_j = (a - C) x (b - a) for the edge's corners a, b taken in a fixed order (the smaller point
// first, lexicographically) and negated when T runs the edge the other way: a triangle sharing
// the edge computes the same m_j bit for bit, so no ray slips between the two. It meets T's plane
// at t = |V| / (s n . d).
//
// The samples: PinholeRays::direction() and samplePosition()'s double path (sample_position.hpp)
// computed lane by lane with the same operations in the same order, so every value is the one
// the scalar code gives (samplePlane() once per distinct triangle of the tile, or, where the rays
// meet many, lane by lane from each ray's own triangle); facingNormal() from each triangle's float
// normal and its unit normal.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "reference/tile_primary_kernel.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h
#include <hwy/highway.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>

#include "sample_position.hpp"
#include "tile_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace sombra::tile_kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

constexpr uint32_t kSide = kTileSide;
constexpr uint32_t kRays = kSide * kSide;

struct PrimaryFrustum {
  float origin[3];
  float invLow[3], invHigh[3];
  bool lowPositive[3], highPositive[3];
};

// The four side planes through the camera C of the tile's pyramid, widened by kPyramidMargin of a
// pixel: n . d > 0 exactly for every ray d of the tile (proved with a bound on the rays' rounding;
// a plane it cannot prove is left out, count says how many are in). A point p of the scene's box
// with float n . p below `threshold` has n . (p - C) < 0: threshold is float n . C less a bound
// on the rounding of both dot products. A box behind a plane holds no point of any ray, and by
// the margin (far above the edge tests' rounding) no triangle a ray's float test could meet:
// culling it changes no hit.
struct TilePyramid {
  float normal[4][3];
  float threshold[4];
  uint32_t count = 0;
};
constexpr float kPyramidMargin = 1.0f / 16.0f;
// Leaves a tile's walk visits from which the next tile of the task tests its pyramid.
constexpr uint32_t kPyramidFromLeaves = 16;

HWY_INLINE uint32_t PrimaryChildren(const TriangleBvh::Node& node, const PrimaryFrustum& f,
                                    const TilePyramid& pyramid, float tMax, float* entry) {
  const hn::CappedTag<float, TriangleBvh::kWidth> dc;
  const size_t n = hn::Lanes(dc);
  uint32_t bits = 0;
  for (size_t c = 0; c < TriangleBvh::kWidth; c += n) {
    auto lower = hn::Zero(dc);
    auto upper = hn::Set(dc, tMax);
    for (int k = 0; k < 3; ++k) {
      const auto origin = hn::Set(dc, f.origin[k]);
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
    auto meets =
        hn::Le(hn::Mul(lower, hn::Set(dc, 1.0f - kCullSlack)), hn::Mul(upper, hn::Set(dc, 1.0f + kCullSlack)));
    // A box wholly behind a side plane of the pyramid (its corner farthest along n behind it)
    // holds no point of any ray.
    for (uint32_t p = 0; p < pyramid.count; ++p) {
      const float* n = pyramid.normal[p];
      const auto corner = [&](int k) { return hn::Load(dc, (n[k] > 0.0f ? node.upper[k] : node.lower[k]) + c); };
      const auto reach =
          hn::MulAdd(hn::Set(dc, n[0]), corner(0), hn::MulAdd(hn::Set(dc, n[1]), corner(1), hn::Mul(hn::Set(dc, n[2]), corner(2))));
      meets = hn::And(meets, hn::Ge(reach, hn::Set(dc, pyramid.threshold[p])));
    }
    hn::Store(lower, dc, entry + c);
    uint8_t maskBits[8] = {};
    hn::StoreMaskBits(dc, meets, maskBits);
    bits |= (uint32_t(maskBits[0]) & ((1u << n) - 1u)) << c;
  }
  return bits;
}

HWY_INLINE bool PointLess(const float* a, const float* b) {
  if (a[0] != b[0]) return a[0] < b[0];
  if (a[1] != b[1]) return a[1] < b[1];
  return a[2] < b[2];
}

// The nearest hit of each of the 64 rays: t (+inf: none) and the index of the triangle hit in
// TriangleBvh::triangles() (kNoTriangle: none).
void TraceRays(const TriangleBvh& bvh, const float* origin, const TilePyramid& pyramid, const float* dx,
               const float* dy, const float* dz, float* tHit, uint32_t* slot, TileCounters& counters) {
  const hn::CappedTag<float, 16> df;
  const hn::RebindToUnsigned<decltype(df)> du;
  const size_t n = hn::Lanes(df);
  const float inf = std::numeric_limits<float>::infinity();
  for (uint32_t v = 0; v < kRays; v += uint32_t(n)) {
    hn::Store(hn::Set(df, inf), df, tHit + v);
    hn::Store(hn::Set(du, TriangleBvh::kNoTriangle), du, slot + v);
  }
  if (bvh.empty()) return;

  PrimaryFrustum f;
  const float* axes[3] = {dx, dy, dz};
  for (int k = 0; k < 3; ++k) {
    f.origin[k] = origin[k];
    auto low = hn::Load(df, axes[k]), high = low;
    for (uint32_t i = uint32_t(n); i < kRays; i += uint32_t(n)) {
      const auto d = hn::Load(df, axes[k] + i);
      low = hn::Min(low, d), high = hn::Max(high, d);
    }
    float lo = hn::GetLane(hn::MinOfLanes(df, low)), hi = hn::GetLane(hn::MaxOfLanes(df, high));
    if (lo == 0.0f) lo = -kTiny;
    if (hi == 0.0f) hi = kTiny;
    f.invLow[k] = 1.0f / lo;
    f.invHigh[k] = 1.0f / hi;
    f.lowPositive[k] = lo > 0.0f;
    f.highPositive[k] = hi > 0.0f;
  }
  float tMax = inf;

  const TriangleBvh::Node* nodes = bvh.nodes();
  const TriangleBvh::Triangle* triangles = bvh.triangles();
  struct Entry {
    uint32_t ref;
    float t;
  };
  Entry stack[TriangleBvh::kWidth * TriangleBvh::kMaxDepth];
  uint32_t top = 0;
  stack[top++] = {0, 0.0f};
  while (top > 0) {
    const Entry item = stack[--top];
    if (item.t * (1.0f - kCullSlack) > tMax * (1.0f + kCullSlack)) continue;
    const uint32_t ref = item.ref;
    if (!TriangleBvh::isLeaf(ref)) {
      ++counters.nodes;
      const TriangleBvh::Node& node = nodes[ref];
      alignas(64) float entry[TriangleBvh::kWidth];
      uint32_t bits = PrimaryChildren(node, f, pyramid, tMax, entry);
      // Nearest child on top of the stack.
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
        stack[top++] = {child, entry[order[k]]};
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
    ++counters.leaves;
    const uint32_t first = TriangleBvh::leafFirst(ref);
    const uint32_t size = TriangleBvh::leafSize(ref);
    bool updated = false;
    for (uint32_t index = first; index < first + size; ++index) {
      const TriangleBvh::Triangle& tri = triangles[index];
      const auto& v = tri.corner;
      const float volume = tri.normal[0] * (v[0][0] - origin[0]) + tri.normal[1] * (v[0][1] - origin[1]) +
                           tri.normal[2] * (v[0][2] - origin[2]);
      if (volume == 0.0f) continue;
      const float sign = volume > 0.0f ? 1.0f : -1.0f;
      float m[3][3];
      for (int j = 0; j < 3; ++j) {
        const float* a = v[j];
        const float* b = v[(j + 1) % 3];
        const bool forward = PointLess(a, b);
        const float* base = forward ? a : b;
        const float* other = forward ? b : a;
        const float r[3] = {base[0] - origin[0], base[1] - origin[1], base[2] - origin[2]};
        const float e[3] = {other[0] - base[0], other[1] - base[1], other[2] - base[2]};
        const float c[3] = {r[1] * e[2] - r[2] * e[1], r[2] * e[0] - r[0] * e[2], r[0] * e[1] - r[1] * e[0]};
        const float s = forward ? sign : -sign;
        for (int k = 0; k < 3; ++k) m[j][k] = s * c[k];
      }
      const auto m00 = hn::Set(df, m[0][0]), m01 = hn::Set(df, m[0][1]), m02 = hn::Set(df, m[0][2]);
      const auto m10 = hn::Set(df, m[1][0]), m11 = hn::Set(df, m[1][1]), m12 = hn::Set(df, m[1][2]);
      const auto m20 = hn::Set(df, m[2][0]), m21 = hn::Set(df, m[2][1]), m22 = hn::Set(df, m[2][2]);
      const auto n0 = hn::Set(df, sign * tri.normal[0]), n1 = hn::Set(df, sign * tri.normal[1]);
      const auto n2 = hn::Set(df, sign * tri.normal[2]);
      const auto distance = hn::Set(df, std::abs(volume));
      const auto hitSlot = hn::Set(du, index);
      const auto zero = hn::Zero(df);
      for (uint32_t w = 0; w < kRays; w += uint32_t(n)) {
        const auto x = hn::Load(df, dx + w), y = hn::Load(df, dy + w), z = hn::Load(df, dz + w);
        // Each e_j in the same order of operations in every triangle, so that shared edges agree.
        const auto e0 = hn::Add(hn::Add(hn::Mul(m00, x), hn::Mul(m01, y)), hn::Mul(m02, z));
        const auto e1 = hn::Add(hn::Add(hn::Mul(m10, x), hn::Mul(m11, y)), hn::Mul(m12, z));
        const auto e2 = hn::Add(hn::Add(hn::Mul(m20, x), hn::Mul(m21, y)), hn::Mul(m22, z));
        const auto inside = hn::And(hn::And(hn::Ge(e0, zero), hn::Ge(e1, zero)), hn::Ge(e2, zero));
        if (hn::AllFalse(df, inside)) continue;
        const auto along = hn::MulAdd(n0, x, hn::MulAdd(n1, y, hn::Mul(n2, z)));
        const auto current = hn::Load(df, tHit + w);
        const auto hit = hn::And(inside, hn::And(hn::Gt(along, zero), hn::Lt(distance, hn::Mul(current, along))));
        if (hn::AllFalse(df, hit)) continue;
        const auto tNew = hn::Div(distance, along);
        const auto closer = hn::And(hit, hn::Lt(tNew, current));
        hn::Store(hn::IfThenElse(closer, tNew, current), df, tHit + w);
        const auto slots = hn::Load(du, slot + w);
        hn::Store(hn::IfThenElse(hn::RebindMask(du, closer), hitSlot, slots), du, slot + w);
        updated = true;
      }
    }
    if (updated) {
      auto most = hn::Zero(df);
      for (uint32_t w = 0; w < kRays; w += uint32_t(n)) most = hn::Max(most, hn::Load(df, tHit + w));
      tMax = hn::GetLane(hn::MaxOfLanes(df, most));
    }
  }
}

// The pyramid of a tile whose rays d = forward + a right + b up (dx, dy, dz: PinholeRays'
// float arithmetic) have a in aRange, b in bRange: each side the plane through the camera spanned
// by up (or right) and the direction of the range's end moved out by kPyramidMargin of a pixel,
// kept where every ray is certainly on its inner side. n . d is linear in (a, b), so its least
// value over the rays is at least the least at the corners of the ranges (in double) less a bound
// on d's rounding (two roundings of each term of each component).
HWY_INLINE TilePyramid MakePyramid(const TriangleBvh& bvh, const GBufferTileView& view, const float* aRange,
                                   const float* bRange) {
  TilePyramid pyramid;
  if (bvh.empty()) return pyramid;
  // The largest |coordinate| per axis of the scene's box (the root's children; empty slots hold
  // infinities).
  float extent[3];
  {
    const hn::CappedTag<float, TriangleBvh::kWidth> dc;
    const TriangleBvh::Node& root = bvh.nodes()[0];
    for (int k = 0; k < 3; ++k) {
      auto most = hn::Zero(dc);
      for (size_t c = 0; c < TriangleBvh::kWidth; c += hn::Lanes(dc)) {
        const auto lower = hn::Abs(hn::Load(dc, root.lower[k] + c)), upper = hn::Abs(hn::Load(dc, root.upper[k] + c));
        most = hn::Max(most, hn::IfThenElseZero(hn::IsFinite(lower), hn::Max(lower, upper)));
      }
      extent[k] = hn::GetLane(hn::MaxOfLanes(dc, most));
    }
  }
  const glm::vec3 forward(view.forward[0], view.forward[1], view.forward[2]);
  const glm::vec3 right(view.right[0], view.right[1], view.right[2]), up(view.up[0], view.up[1], view.up[2]);
  const float margin = kPyramidMargin * view.pixelScale;
  const glm::vec3 inside = forward + 0.5f * (aRange[0] + aRange[1]) * right + 0.5f * (bRange[0] + bRange[1]) * up;
  const glm::vec3 sides[4] = {glm::cross(forward + (aRange[0] - margin) * right, up),
                              glm::cross(forward + (aRange[1] + margin) * right, up),
                              glm::cross(forward + (bRange[0] - margin) * up, right),
                              glm::cross(forward + (bRange[1] + margin) * up, right)};
  const double largestA = std::max(std::abs(aRange[0]), std::abs(aRange[1]));
  const double largestB = std::max(std::abs(bRange[0]), std::abs(bRange[1]));
  for (const glm::vec3& side : sides) {
    const glm::vec3 normal = glm::dot(side, inside) < 0.0f ? -side : side;
    double least = std::numeric_limits<double>::infinity(), spread = 0.0;
    for (int k = 0; k < 3; ++k)
      spread += std::abs(double(normal[k])) *
                (std::abs(double(forward[k])) + largestA * std::abs(double(right[k])) + largestB * std::abs(double(up[k])));
    for (const float a : {aRange[0], aRange[1]})
      for (const float b : {bRange[0], bRange[1]}) {
        double dot = 0.0;
        for (int k = 0; k < 3; ++k)
          dot += double(normal[k]) * (double(forward[k]) + double(a) * double(right[k]) + double(b) * double(up[k]));
        least = std::min(least, dot);
      }
    // 2^-20 of the spread: d's rounding (3 units of 2^-24) and the double sums' with room to spare.
    if (!(least > double(kCullSlack) * spread)) continue;
    // n . p and n . C in float are each within 3 units of 2^-24 of sum |n_k| |x_k|.
    float bound = 0.0f;
    for (int k = 0; k < 3; ++k) {
      pyramid.normal[pyramid.count][k] = normal[k];
      bound += std::abs(normal[k]) * (extent[k] + std::abs(view.origin[k]));
    }
    const float nc = normal.x * view.origin[0] + normal.y * view.origin[1] + normal.z * view.origin[2];
    pyramid.threshold[pyramid.count] = nc - kCullSlack * bound;
    // Where the bound overflows, n . p may too: no plane.
    if (std::isfinite(pyramid.threshold[pyramid.count])) ++pyramid.count;
  }
  return pyramid;
}

// samplePlane() lane by lane: each lane the plane of its own triangle.
template <class DD>
struct PlaneLanes {
  hn::Vec<DD> n[3], m[3], offset, offsetMagnitude;
};

// samplePlane() of the triangles whose corners (in double) the lanes of c hold, by its operations
// in its order.
template <class DD, class VD = hn::Vec<DD>>
HWY_INLINE PlaneLanes<DD> PlaneOfCorners(DD dd, const VD (&c)[3][3], const double* origin) {
  const auto e1x = hn::Sub(c[1][0], c[0][0]), e1y = hn::Sub(c[1][1], c[0][1]), e1z = hn::Sub(c[1][2], c[0][2]);
  const auto e2x = hn::Sub(c[2][0], c[0][0]), e2y = hn::Sub(c[2][1], c[0][1]), e2z = hn::Sub(c[2][2], c[0][2]);
  PlaneLanes<DD> p;
  p.n[0] = hn::Sub(hn::Mul(e1y, e2z), hn::Mul(e1z, e2y));
  p.n[1] = hn::Sub(hn::Mul(e1z, e2x), hn::Mul(e1x, e2z));
  p.n[2] = hn::Sub(hn::Mul(e1x, e2y), hn::Mul(e1y, e2x));
  p.m[0] = hn::Add(hn::Abs(hn::Mul(e1y, e2z)), hn::Abs(hn::Mul(e1z, e2y)));
  p.m[1] = hn::Add(hn::Abs(hn::Mul(e1z, e2x)), hn::Abs(hn::Mul(e1x, e2z)));
  p.m[2] = hn::Add(hn::Abs(hn::Mul(e1x, e2y)), hn::Abs(hn::Mul(e1y, e2x)));
  const auto cx = hn::Sub(c[0][0], hn::Set(dd, origin[0])), cy = hn::Sub(c[0][1], hn::Set(dd, origin[1]));
  const auto cz = hn::Sub(c[0][2], hn::Set(dd, origin[2]));
  p.offset = hn::Add(hn::Add(hn::Mul(p.n[0], cx), hn::Mul(p.n[1], cy)), hn::Mul(p.n[2], cz));
  p.offsetMagnitude =
      hn::Add(hn::Add(hn::Mul(p.m[0], hn::Abs(cx)), hn::Mul(p.m[1], hn::Abs(cy))), hn::Mul(p.m[2], hn::Abs(cz)));
  return p;
}

// One triangle's samplePlane() in every lane.
template <class DD>
HWY_INLINE PlaneLanes<DD> PlaneOfTriangle(DD dd, const SamplePlane& plane) {
  PlaneLanes<DD> p;
  for (int k = 0; k < 3; ++k) p.n[k] = hn::Set(dd, plane.n[k]), p.m[k] = hn::Set(dd, plane.m[k]);
  p.offset = hn::Set(dd, plane.offset);
  p.offsetMagnitude = hn::Set(dd, plane.offsetMagnitude);
  return p;
}

// sampleOnPlane() and sampleInDouble()'s test for the rays i.. of one vector, each lane on its
// plane: lanes in `take` get their positions and whether each is precise.
template <class DD>
HWY_INLINE void SampleLanes(DD dd, const PlaneLanes<DD>& plane, const double* origin, const float* const dir[3],
                            size_t i, hn::Mask<hn::Rebind<float, DD>> take, float* px, float* py, float* pz,
                            float* precise) {
  const hn::Rebind<float, DD> dh;
  const auto nx = plane.n[0], ny = plane.n[1], nz = plane.n[2];
  const auto mx = plane.m[0], my = plane.m[1], mz = plane.m[2];
  const auto offset = plane.offset, offsetMagnitude = plane.offsetMagnitude;
  const auto ox = hn::Set(dd, origin[0]), oy = hn::Set(dd, origin[1]), oz = hn::Set(dd, origin[2]);
  // sampleOnPlane().
  const auto dx = hn::PromoteTo(dd, hn::LoadU(dh, dir[0] + i)), dy = hn::PromoteTo(dd, hn::LoadU(dh, dir[1] + i));
  const auto dz = hn::PromoteTo(dd, hn::LoadU(dh, dir[2] + i));
  const auto along = hn::Add(hn::Add(hn::Mul(nx, dx), hn::Mul(ny, dy)), hn::Mul(nz, dz));
  const auto alongMagnitude =
      hn::Add(hn::Add(hn::Mul(mx, hn::Abs(dx)), hn::Mul(my, hn::Abs(dy))), hn::Mul(mz, hn::Abs(dz)));
  const auto s = hn::Div(offset, along);
  const auto qx = hn::Add(ox, hn::Mul(s, dx)), qy = hn::Add(oy, hn::Mul(s, dy)), qz = hn::Add(oz, hn::Mul(s, dz));
  const auto u = hn::Set(dd, kRoundoff);
  const auto relative = hn::Mul(
      u, hn::Add(hn::Add(hn::Div(hn::Mul(hn::Set(dd, kOffsetUnits), offsetMagnitude), hn::Abs(offset)),
                         hn::Div(hn::Mul(hn::Set(dd, kAlongUnits), alongMagnitude), hn::Abs(along))),
                 hn::Set(dd, 3.0)));
  const auto reach = hn::Max(hn::Abs(hn::Mul(s, dx)), hn::Max(hn::Abs(hn::Mul(s, dy)), hn::Abs(hn::Mul(s, dz))));
  const auto size = hn::Max(hn::Abs(qx), hn::Max(hn::Abs(qy), hn::Abs(qz)));
  const auto error = hn::Add(hn::Mul(reach, relative), hn::Mul(hn::Mul(hn::Set(dd, 2.0), u), size));
  const auto fx = hn::DemoteTo(dh, qx), fy = hn::DemoteTo(dh, qy), fz = hn::DemoteTo(dh, qz);
  // sampleUlp of the float position.
  const hn::RebindToUnsigned<decltype(dh)> duh;
  const auto biggest = hn::Max(hn::Abs(fx), hn::Max(hn::Abs(fy), hn::Abs(fz)));
  const auto exponent = hn::ShiftRight<23>(hn::BitCast(duh, biggest));
  const auto ulp = hn::IfThenElse(hn::RebindMask(dh, hn::Gt(exponent, hn::Set(duh, 24u))),
                                  hn::BitCast(dh, hn::ShiftLeft<23>(hn::Sub(exponent, hn::Set(duh, 23u)))),
                                  hn::Set(dh, 0x1p-126f));
  const auto ok = hn::Le(error, hn::Mul(hn::Set(dd, 0.5), hn::PromoteTo(dd, ulp)));
  hn::BlendedStore(fx, take, dh, px + i);
  hn::BlendedStore(fy, take, dh, py + i);
  hn::BlendedStore(fz, take, dh, pz + i);
  hn::BlendedStore(hn::DemoteTo(dh, hn::IfThenElseZero(ok, hn::Set(dd, 1.0))), take, dh, precise + i);
}

// Tiles whose rays change triangle from one ray to the next at least this often take the lane
// by lane samples (a per-triangle pass costs about one lane-by-lane vector of rays).
constexpr uint32_t kLaneSamplesAt = 16;

// How often ray i + 1 of a tile meets another triangle (or none) than ray i.
HWY_INLINE uint32_t SlotChanges(const uint32_t* slot) {
  const hn::CappedTag<uint32_t, 16> du;
  const size_t n = hn::Lanes(du);
  uint32_t changes = 0;
  for (uint32_t i = 0; i + n < kRays; i += uint32_t(n))
    changes += uint32_t(hn::CountTrue(du, hn::Ne(hn::Load(du, slot + i), hn::LoadU(du, slot + i + 1))));
  for (uint32_t i = uint32_t(kRays - n); i + 1 < kRays; ++i) changes += slot[i] != slot[i + 1];
  return changes;
}

void TraceGBufferTileImpl(const TriangleBvh& bvh, const GBufferTileView& view, uint32_t x0, uint32_t y0,
                          const GBufferTarget& target, GBufferTileLeftovers& leftovers, TileCounters& counters) {
  const hn::CappedTag<float, 16> df;
  const size_t n = hn::Lanes(df);
  // Directions of PinholeRays::direction(x + 0.5, y + 0.5); lanes outside the image repeat the
  // tile's first pixel, which is inside.
  alignas(64) float dx[kRays], dy[kRays], dz[kRays];
  float aRange[2], bRange[2];  // the rays' smallest and largest a and b
  {
    auto aLow = hn::Set(df, std::numeric_limits<float>::infinity()), aHigh = hn::Neg(aLow);
    auto bLow = aLow, bHigh = aHigh;
    const hn::RebindToSigned<decltype(df)> di;
    const auto lane = hn::Iota(di, 0);
    const auto scale = hn::Set(df, view.pixelScale), halfWidth = hn::Set(df, view.halfWidth);
    const auto halfHeight = hn::Set(df, view.halfHeight), half = hn::Set(df, 0.5f);
    const auto first = hn::Set(df, float(x0)), firstRow = hn::Set(df, float(y0));
    const auto width = hn::Set(df, float(view.width)), height = hn::Set(df, float(view.height));
    for (uint32_t i = 0; i < kRays; i += uint32_t(n)) {
      const auto index = hn::Add(lane, hn::Set(di, int32_t(i)));
      auto x = hn::Add(first, hn::ConvertTo(df, hn::And(index, hn::Set(di, int32_t(kSide - 1)))));
      auto y = hn::Add(firstRow, hn::ConvertTo(df, hn::ShiftRight<3>(index)));
      static_assert(kSide == 8);
      const auto outside = hn::Or(hn::Ge(x, width), hn::Ge(y, height));
      x = hn::IfThenElse(outside, first, x);
      y = hn::IfThenElse(outside, firstRow, y);
      const auto a = hn::Sub(hn::Mul(hn::Add(x, half), scale), halfWidth);
      const auto b = hn::Sub(halfHeight, hn::Mul(hn::Add(y, half), scale));
      aLow = hn::Min(aLow, a), aHigh = hn::Max(aHigh, a), bLow = hn::Min(bLow, b), bHigh = hn::Max(bHigh, b);
      float* const out[3] = {dx, dy, dz};
      for (int k = 0; k < 3; ++k) {
        const auto d = hn::Add(hn::Add(hn::Set(df, view.forward[k]), hn::Mul(a, hn::Set(df, view.right[k]))),
                               hn::Mul(b, hn::Set(df, view.up[k])));
        hn::Store(d, df, out[k] + i);
      }
    }
    aRange[0] = hn::GetLane(hn::MinOfLanes(df, aLow)), aRange[1] = hn::GetLane(hn::MaxOfLanes(df, aHigh));
    bRange[0] = hn::GetLane(hn::MinOfLanes(df, bLow)), bRange[1] = hn::GetLane(hn::MaxOfLanes(df, bHigh));
  }
  // The pyramid pays where tiles visit many leaves (triangles smaller than the tile): taken when
  // the last tile of the task did.
  const TilePyramid pyramid =
      counters.lastTileLeaves >= kPyramidFromLeaves ? MakePyramid(bvh, view, aRange, bRange) : TilePyramid();
  const uint64_t leavesBefore = counters.leaves;
  alignas(64) float tHit[kRays];
  alignas(64) uint32_t slot[kRays];
  TraceRays(bvh, view.origin, pyramid, dx, dy, dz, tHit, slot, counters);
  counters.lastTileLeaves = uint32_t(counters.leaves - leavesBefore);

  // Per ray: the scene triangle hit, the sample on its plane (samplePosition()'s double path) and
  // the normal (facingNormal()). A tile of few distinct triangles computes each one's plane once;
  // one of many (each ray near its own) computes them lane by lane. Both give the same bits.
  const TriangleBvh::Triangle* triangles = bvh.triangles();
  alignas(64) uint32_t triangle[kRays];
  alignas(64) float px[kRays] = {}, py[kRays] = {}, pz[kRays] = {}, nx[kRays] = {}, ny[kRays] = {}, nz[kRays] = {};
  alignas(64) float precise[kRays] = {};
  if (SlotChanges(slot) < kLaneSamplesAt) {
    // The distinct triangles hit, and each ray's.
    uint32_t unique[kRays];
    uint64_t lanesOf[kRays];
    uint32_t uniqueCount = 0;
    {
      const hn::RebindToUnsigned<decltype(df)> du;
      uint64_t left = 0;  // rays with a hit not yet given to a distinct triangle
      for (uint32_t i = 0; i < kRays; i += uint32_t(n)) {
        const auto hit = hn::Ne(hn::Load(du, slot + i), hn::Set(du, TriangleBvh::kNoTriangle));
        uint8_t bits[8] = {};
        hn::StoreMaskBits(du, hit, bits);
        uint64_t lanes = 0;
        std::memcpy(&lanes, bits, sizeof bits);
        left |= lanes << i;
        hn::Store(hn::Set(du, TriangleBvh::kNoTriangle), du, triangle + i);
      }
      while (left) {
        const uint32_t s = slot[__builtin_ctzll(left)];
        const auto same = hn::Set(du, s), id = hn::Set(du, triangles[s].id);
        uint64_t lanes = 0;
        for (uint32_t i = 0; i < kRays; i += uint32_t(n)) {
          const auto mine = hn::Eq(hn::Load(du, slot + i), same);
          uint8_t bits[8] = {};
          hn::StoreMaskBits(du, mine, bits);
          uint64_t chunk = 0;
          std::memcpy(&chunk, bits, sizeof bits);
          lanes |= chunk << i;
          hn::Store(hn::IfThenElse(mine, id, hn::Load(du, triangle + i)), du, triangle + i);
        }
        unique[uniqueCount] = s;
        lanesOf[uniqueCount++] = lanes;
        left &= ~lanes;
      }
    }
    // Per distinct triangle: the samples of its rays (samplePosition()'s double path) and their
    // normals (facingNormal()).
    {
      const hn::CappedTag<double, 8> dd;
      const hn::Rebind<float, decltype(dd)> dh;
      const size_t lanes = hn::Lanes(dd);
      const double origin[3] = {view.origin[0], view.origin[1], view.origin[2]};
      const glm::vec3 o(view.origin[0], view.origin[1], view.origin[2]);
      const float* const dirs[3] = {dx, dy, dz};
      for (uint32_t u = 0; u < uniqueCount; ++u) {
        const TriangleBvh::Triangle& tri = triangles[unique[u]];
        const auto corner = [&](int c) { return glm::vec3(tri.corner[c][0], tri.corner[c][1], tri.corner[c][2]); };
        const SamplePlane plane = samplePlane(o, corner(0), corner(1), corner(2));
        const uint64_t mask = lanesOf[u];
        for (size_t i = 0; i < kRays; i += lanes) {
          const uint32_t take = uint32_t((mask >> i) & ((1ull << lanes) - 1ull));
          if (!take) continue;
          uint8_t takeBits[8] = {};
          std::memcpy(takeBits, &take, sizeof take);
          SampleLanes(dd, PlaneOfTriangle(dd, plane), origin, dirs, i, hn::LoadMaskBits(dh, takeBits), px, py, pz,
                      precise);
        }
        const float* face = target.faceNormal + 3 * size_t(tri.id);
        const float* unit = target.unitNormal + 3 * size_t(tri.id);
        const auto fx = hn::Set(df, face[0]), fy = hn::Set(df, face[1]), fz = hn::Set(df, face[2]);
        const auto ux = hn::Set(df, unit[0]), uy = hn::Set(df, unit[1]), uz = hn::Set(df, unit[2]);
        for (uint32_t i = 0; i < kRays; i += uint32_t(n)) {
          if (((mask >> i) & ((n >= 64 ? 0ull : 1ull << n) - 1ull)) == 0) continue;
          const auto x = hn::Load(df, dx + i), y = hn::Load(df, dy + i), z = hn::Load(df, dz + i);
          const auto dot = hn::Add(hn::Add(hn::Mul(fx, x), hn::Mul(fy, y)), hn::Mul(fz, z));
          const auto flip = hn::Gt(dot, hn::Zero(df));
          const auto mine = hn::RebindMask(df, hn::Eq(hn::Load(hn::RebindToUnsigned<decltype(df)>(), slot + i),
                                                     hn::Set(hn::RebindToUnsigned<decltype(df)>(), unique[u])));
          hn::Store(hn::IfThenElse(mine, hn::IfThenElse(flip, hn::Neg(ux), ux), hn::Load(df, nx + i)), df, nx + i);
          hn::Store(hn::IfThenElse(mine, hn::IfThenElse(flip, hn::Neg(uy), uy), hn::Load(df, ny + i)), df, ny + i);
          hn::Store(hn::IfThenElse(mine, hn::IfThenElse(flip, hn::Neg(uz), uz), hn::Load(df, nz + i)), df, nz + i);
        }
      }
    }
  } else {
    const hn::CappedTag<double, 8> dd;
    const hn::Rebind<float, decltype(dd)> dh;
    const hn::RebindToUnsigned<decltype(dh)> duh;
    const hn::RebindToSigned<decltype(dh)> dih;
    const size_t lanes = hn::Lanes(dd);
    const double origin[3] = {view.origin[0], view.origin[1], view.origin[2]};
    const float* const dirs[3] = {dx, dy, dz};
    static_assert(sizeof(TriangleBvh::Triangle) == 16 * sizeof(float));
    const float* base = reinterpret_cast<const float*>(triangles);
    const uint32_t* baseBits = reinterpret_cast<const uint32_t*>(triangles);
    const auto none = hn::Set(duh, TriangleBvh::kNoTriangle);
    for (size_t i = 0; i < kRays; i += lanes) {
      const auto slots = hn::LoadU(duh, slot + i);
      const auto hit = hn::Ne(slots, none);
      const auto hitF = hn::RebindMask(dh, hit);
      if (hn::AllFalse(duh, hit)) {
        hn::StoreU(none, duh, triangle + i);
        continue;
      }
      // Missing lanes read triangle 0.
      const auto offset = hn::BitCast(dih, hn::ShiftLeft<4>(hn::IfThenElseZero(hit, slots)));
      hn::Vec<decltype(dd)> c[3][3];
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) c[j][k] = hn::PromoteTo(dd, hn::GatherIndex(dh, base + 3 * j + k, offset));
      const auto ids = hn::GatherIndex(duh, baseBits + offsetof(TriangleBvh::Triangle, id) / sizeof(uint32_t), offset);
      hn::StoreU(hn::IfThenElse(hit, ids, none), duh, triangle + i);
      SampleLanes(dd, PlaneOfCorners(dd, c, origin), origin, dirs, i, hitF, px, py, pz, precise);
      // facingNormal() from the triangle's float normal and unit normal.
      const auto normalIndex = hn::BitCast(dih, hn::Mul(hn::IfThenElseZero(hit, ids), hn::Set(duh, 3u)));
      const auto fx = hn::GatherIndex(dh, target.faceNormal, normalIndex);
      const auto fy = hn::GatherIndex(dh, target.faceNormal + 1, normalIndex);
      const auto fz = hn::GatherIndex(dh, target.faceNormal + 2, normalIndex);
      const auto ux = hn::GatherIndex(dh, target.unitNormal, normalIndex);
      const auto uy = hn::GatherIndex(dh, target.unitNormal + 1, normalIndex);
      const auto uz = hn::GatherIndex(dh, target.unitNormal + 2, normalIndex);
      const auto x = hn::LoadU(dh, dx + i), y = hn::LoadU(dh, dy + i), z = hn::LoadU(dh, dz + i);
      const auto dot = hn::Add(hn::Add(hn::Mul(fx, x), hn::Mul(fy, y)), hn::Mul(fz, z));
      const auto flip = hn::Gt(dot, hn::Zero(dh));
      hn::BlendedStore(hn::IfThenElse(flip, hn::Neg(ux), ux), hitF, dh, nx + i);
      hn::BlendedStore(hn::IfThenElse(flip, hn::Neg(uy), uy), hitF, dh, ny + i);
      hn::BlendedStore(hn::IfThenElse(flip, hn::Neg(uz), uz), hitF, dh, nz + i);
    }
  }
  // Write the tile's pixels row by row; note the ones the vectors cannot finish.
  const hn::CappedTag<float, kSide> dr;
  const hn::RebindToUnsigned<decltype(dr)> dru;
  const size_t rowLanes = hn::Lanes(dr);
  const auto none = hn::Set(dru, TriangleBvh::kNoTriangle);
  const uint32_t columns = std::min(kSide, view.width - x0), rows = std::min(kSide, view.height - y0);
  for (uint32_t row = 0; row < rows; ++row) {
    const size_t first = size_t(y0 + row) * view.width + x0;
    for (uint32_t c = 0; c < kSide; c += uint32_t(rowLanes)) {
      const uint32_t i = row * kSide + c;
      const auto ids = hn::Load(dru, triangle + i);
      const auto hit = hn::Ne(ids, none);
      const auto hitF = hn::RebindMask(dr, hit);
      const auto x = hn::IfThenElseZero(hitF, hn::Load(dr, px + i)), y = hn::IfThenElseZero(hitF, hn::Load(dr, py + i));
      const auto z = hn::IfThenElseZero(hitF, hn::Load(dr, pz + i));
      const auto u = hn::IfThenElseZero(hitF, hn::Load(dr, nx + i)), v = hn::IfThenElseZero(hitF, hn::Load(dr, ny + i));
      const auto w = hn::IfThenElseZero(hitF, hn::Load(dr, nz + i));
      const auto out = hn::IfThenElse(hit, ids, hn::Set(dru, GBuffer::kNoHit));
      if (c + rowLanes <= columns) {
        hn::StoreInterleaved3(x, y, z, dr, &target.position[first + c].x);
        hn::StoreInterleaved3(u, v, w, dr, &target.normal[first + c].x);
        hn::StoreU(out, dru, target.triangle + first + c);
      } else {
        alignas(64) float bx[kSide], by[kSide], bz[kSide], bu[kSide], bv[kSide], bw[kSide];
        alignas(64) uint32_t bo[kSide];
        hn::Store(x, dr, bx), hn::Store(y, dr, by), hn::Store(z, dr, bz);
        hn::Store(u, dr, bu), hn::Store(v, dr, bv), hn::Store(w, dr, bw), hn::Store(out, dru, bo);
        for (uint32_t k = 0; c + k < columns && k < rowLanes; ++k) {
          target.position[first + c + k] = glm::vec3(bx[k], by[k], bz[k]);
          target.normal[first + c + k] = glm::vec3(bu[k], bv[k], bw[k]);
          target.triangle[first + c + k] = bo[k];
        }
      }
    }
    for (uint32_t c = 0; c < columns; ++c) {
      const uint32_t i = row * kSide + c;
      const uint32_t t = triangle[i];
      if (t == TriangleBvh::kNoTriangle || (precise[i] != 0.0f && !target.zeroLength[t])) continue;
      leftovers.pixel[leftovers.count] = uint32_t(first + c);
      leftovers.direction[leftovers.count][0] = dx[i];
      leftovers.direction[leftovers.count][1] = dy[i];
      leftovers.direction[leftovers.count][2] = dz[i];
      ++leftovers.count;
    }
  }
}

}  // namespace sombra::tile_kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace sombra::tile_kernels {

HWY_EXPORT(TraceGBufferTileImpl);

void traceGBufferTile(const TriangleBvh& bvh, const GBufferTileView& view, uint32_t x0, uint32_t y0,
                      const GBufferTarget& target, GBufferTileLeftovers& leftovers, TileCounters& counters) {
  HWY_DYNAMIC_DISPATCH(TraceGBufferTileImpl)(bvh, view, x0, y0, target, leftovers, counters);
}

}  // namespace sombra::tile_kernels
#endif
