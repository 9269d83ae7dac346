#pragma once
// The SIMD kernels of the tile tracer (Google Highway, dynamic dispatch): one tile of up to
// kTileRays rays traced through a TriangleBvh by the tile's frustum.
#include <algorithm>
#include <cstdint>

#include <glm/glm.hpp>

#include "sombra/image/gbuffer.hpp"
#include "triangle_bvh.hpp"

namespace sombra::tile_kernels {

constexpr uint32_t kTileRays = 256;
// A tile of the G-buffer: kTileSide x kTileSide pixels, each kernel's gather and its frustum.
constexpr uint32_t kTileSide = 8;
// Relative padding of every float bound for the bounds' own rounding.
constexpr float kCullSlack = 0x1p-20f;
// Above the flush-to-zero range, below any length that matters.
constexpr float kTiny = 1e-30f;
constexpr uint32_t kWords = kTileRays / 64;
// Undecided (ray, triangle) pairs one tile keeps for the exact decision; beyond, the ray is
// undecided as a whole.
constexpr uint32_t kMaxPairs = 128;

// One bit per ray of a tile.
struct RayBits {
  uint64_t word[kWords] = {};
  bool test(uint32_t i) const { return (word[i >> 6] >> (i & 63)) & 1u; }
  void set(uint32_t i) { word[i >> 6] |= 1ull << (i & 63); }
  bool any() const {
    uint64_t a = 0;
    for (uint64_t w : word) a |= w;
    return a != 0;
  }
};

// The light of a tile's shadow rays: a point light at `point`, or a directional one towards
// `direction` (every ray the open ray from its sample along it).
struct ShadowLight {
  bool directional = false;
  float point[3] = {0.0f, 0.0f, 0.0f};
  float direction[3] = {0.0f, 0.0f, 0.0f};
};

// Groups of a shadow tile's rays, each traced by its own frustum within the tile's walk.
constexpr uint32_t kGroupAlign = 16;
constexpr uint32_t kMaxGroups = kTileRays / kGroupAlign;

// Shadow rays of one tile, as their samples relative to an anchor: the point light, or for a
// directional light the tile's first sample.
struct ShadowTile {
  uint32_t count = 0;                  // lanes, at most kTileRays; lanes from count on are padding
  // The rays in groups: group g the rays [groupFirst[g], groupFirst[g] + groupRays[g]), each
  // groupFirst a multiple of kGroupAlign, the groups in order and apart; lanes below count in no
  // group are padding. groups 0: one group of rays [0, count).
  uint32_t groups = 0;
  uint32_t groupFirst[kMaxGroups];
  uint32_t groupRays[kMaxGroups];
  float anchor[3] = {0.0f, 0.0f, 0.0f};
  alignas(64) float qx[kTileRays];     // float(sample - anchor)
  alignas(64) float qy[kTileRays];
  alignas(64) float qz[kTileRays];
  alignas(64) uint32_t own[kTileRays];  // duplicate class of the sample's triangle
  // Bound on |float sample - exact sample| per coordinate, over the tile's rays.
  float sampleError = 0.0f;
};

struct ShadowTileResult {
  RayBits occluded;   // some triangle certainly crosses the ray's segment
  RayBits undecided;  // not occluded, but a triangle's crossing could not be decided
  RayBits overflow;   // undecided with pairs beyond kMaxPairs
  uint32_t pairCount = 0;
  uint8_t pairRay[kMaxPairs];
  uint32_t pairTriangle[kMaxPairs];  // scene triangle index
  // Work counters.
  uint32_t nodesVisited = 0;
  uint32_t leavesVisited = 0;
};

// The triangles that last occluded rays of a tile, most recent first; a tile tests them before
// traversing the tree. Used by one thread, from tile to neighbouring tile.
struct OccluderCache {
  static constexpr uint32_t kSize = 4;
  uint32_t triangle[kSize];  // indices into TriangleBvh::triangles()
  uint32_t count = 0;
  void remember(uint32_t t) {
    uint32_t k = 0;
    while (k < count && triangle[k] != t) ++k;
    if (k == count && count < kSize) ++count;
    for (uint32_t i = std::min(k, kSize - 1); i > 0; --i) triangle[i] = triangle[i - 1];
    triangle[0] = t;
  }
};

// Ray i is occluded iff some triangle T of the tree, other than the class tile.own[i], has the
// sample and the light strictly on opposite sides of its plane and meets the segment (the ray,
// for a directional light) in its closed interior. Every sign is taken from float arithmetic with
// a bound on its rounding and on tile.sampleError; a sign the bound cannot tell leaves the pair
// undecided. Padding lanes (up to the next multiple of 16 after count, and those between groups)
// must hold 0 (q) and kNoTriangle or any class (own); their bits in `result` stay 0. `result`
// must be default-initialized.
void traceShadowTile(const TriangleBvh& bvh, const ShadowLight& light, const ShadowTile& tile,
                     OccluderCache& cache, ShadowTileResult& result);

// Work done, for the benchmarks.
struct TileCounters {
  uint64_t nodes = 0;
  uint64_t leaves = 0;
  uint32_t lastTileLeaves = 0;  // the leaves of the last tile traced
};

// A view as PinholeRays makes it.
struct GBufferTileView {
  float origin[3], forward[3], right[3], up[3];
  float pixelScale = 0.0f, halfWidth = 0.0f, halfHeight = 0.0f;
  uint32_t width = 0, height = 0;
};

// Where a tile's G-buffer samples go (row-major, width x height), and the per-triangle normals
// they are made from: faceNormal the float (v1 - v0) x (v2 - v0), unitNormal it divided by its
// float length, zeroLength where that length is 0 (3 floats, 3 floats, 1 byte per scene
// triangle).
struct GBufferTarget {
  glm::vec3* position = nullptr;
  glm::vec3* normal = nullptr;
  uint32_t* triangle = nullptr;
  const float* faceNormal = nullptr;
  const float* unitNormal = nullptr;
  const uint8_t* zeroLength = nullptr;
};

// Pixels of a tile whose sample the vectors could not finish: samplePosition() needs exact
// rationals, or the triangle's normal has zero length. Their triangle is already written.
struct GBufferTileLeftovers {
  static constexpr uint32_t kMax = 64;
  uint32_t count = 0;
  uint32_t pixel[kMax];
  float direction[kMax][3];
};

// The 8x8-pixel tile with top-left pixel (x0, y0): per pixel the nearest triangle its ray meets
// in the closed interior, in front of the camera (t > 0). Watertight: an edge shared by two
// triangles (the same corner coordinates) gives both the same edge function with opposite signs,
// so a ray through the shared edge meets at least one of them. Writes triangle, position and
// normal of every pixel inside the image, as traceGBuffer() does (background: kNoHit and zeros).
void traceGBufferTile(const TriangleBvh& bvh, const GBufferTileView& view, uint32_t x0, uint32_t y0,
                      const GBufferTarget& target, GBufferTileLeftovers& leftovers, TileCounters& counters);

// The shadow tile of the 8x8 pixels from (x0, y0) of a G-buffer: its surface samples (background
// skipped) in row order relative to the light's anchor, own = duplicateClass[triangle], the
// samples' error the largest sampleUlp(); pixel[i] is ray i's pixel index (`pixel` holds
// kTileRays entries; those past the rays may be overwritten). A tile of background only gets
// count 0 and nothing else.
void gatherShadowTile(const glm::vec3* position, const uint32_t* triangle, uint32_t width, uint32_t height,
                      uint32_t x0, uint32_t y0, const ShadowLight& light, const uint32_t* duplicateClass,
                      ShadowTile& tile, uint32_t* pixel);

// The exact sign of the light's side of a triangle's plane: det(v0 - L, v1 - L, v2 - L) for a
// point light L, n . D for a directional one towards D (n = (v1 - v0) x (v2 - v0)).
int exactLightSide(const TriangleBvh::Triangle& t, const ShadowLight& light);

}  // namespace sombra::tile_kernels
