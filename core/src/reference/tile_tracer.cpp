#include "sombra/reference/tile_tracer.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include <fmt/core.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "flush_denormals.hpp"
#include "pair_decision.hpp"
#include "rounding_modes.hpp"
#include "sample_position.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/exact_shadow_mask.hpp"
#include "sombra/reference/pinhole_rays.hpp"
#include "sombra/reference/shadow_tracer.hpp"
#include "tile_kernels.hpp"
#include "triangle_bvh.hpp"

namespace sombra {
namespace {

using tile_kernels::kTileSide;
// Tiles per task (in blocks of them, see kBlockTiles): consecutive ones of a row, so that the
// occluder cache carries over.
constexpr uint32_t kTilesPerTask = 8;

// The first pixel whose triangle is neither kNoHit nor below `count`; triangle.size() if none.
size_t firstUnknownTriangle(const std::vector<uint32_t>& triangle, uint32_t count) {
  return tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, triangle.size(), size_t(1) << 16), triangle.size(),
      [&](const tbb::blocked_range<size_t>& r, size_t found) {
        if (found < r.begin()) return found;
        uint32_t bad = 0;  // whether the block has one, without a branch per pixel
        for (size_t i = r.begin(); i != r.end(); ++i) bad |= uint32_t(triangle[i] != GBuffer::kNoHit && triangle[i] >= count);
        if (!bad) return found;
        for (size_t i = r.begin(); i != r.end(); ++i)
          if (triangle[i] != GBuffer::kNoHit && triangle[i] >= count) return std::min(found, i);
        return found;
      },
      [](size_t a, size_t b) { return std::min(a, b); });
}

// Brings the G-buffer rows of the tile at (x0, y0) towards the cache, for the next tile's gather.
void prefetchTile(const GBuffer& gbuffer, uint32_t x0, uint32_t y0) {
  const uint32_t rows = std::min(kTileSide, gbuffer.height - std::min(gbuffer.height, y0));
  for (uint32_t row = 0; row < rows; ++row) {
    const size_t first = size_t(y0 + row) * gbuffer.width + x0;
    const char* position = reinterpret_cast<const char*>(gbuffer.position.data() + first);
    for (uint32_t byte = 0; byte < kTileSide * sizeof(glm::vec3); byte += 64) __builtin_prefetch(position + byte);
    __builtin_prefetch(position + kTileSide * sizeof(glm::vec3) - 1);
    __builtin_prefetch(gbuffer.triangle.data() + first);
    __builtin_prefetch(gbuffer.triangle.data() + first + kTileSide - 1);
  }
}

// A ray the tile kernel left undecided: its pixel and the triangles it could not decide, or none
// (overflow: too many to keep) when it must be traced again alone.
struct UndecidedRay {
  uint32_t pixel = 0;
  bool overflow = false;
  std::vector<uint32_t> triangles;
};

// A light as the shadow tiles take it. The tiles take directional lights and point lights at a
// float position (w divides x, y and z exactly); `pair` is the light as the pair decisions take
// it, w 1 or 0.
struct TiledLight {
  bool tiled = false;
  tile_kernels::ShadowLight shadow;
  glm::vec3 point{0.0f};
  glm::vec4 pair{0.0f};
};

TiledLight tiledLight(const glm::vec4& light) {
  TiledLight t;
  t.shadow.directional = light.w == 0.0f;
  t.point = t.shadow.directional ? glm::vec3(0.0f) : glm::vec3(light) / light.w;
  t.tiled = std::isfinite(t.point.x) && std::isfinite(t.point.y) && std::isfinite(t.point.z) &&
            std::isfinite(light.x) && std::isfinite(light.y) && std::isfinite(light.z);
  for (int k = 0; k < 3 && t.tiled && !t.shadow.directional; ++k)
    t.tiled = double(t.point[k]) * double(light.w) == double(light[k]);
  if (t.shadow.directional) t.tiled = t.tiled && glm::vec3(light) != glm::vec3(0.0f);
  for (int k = 0; k < 3; ++k) {
    t.shadow.point[k] = t.point[k];
    t.shadow.direction[k] = light[k];
  }
  t.pair = t.shadow.directional ? glm::vec4(glm::vec3(light), 0.0f) : glm::vec4(t.point, 1.0f);
  return t;
}

// Work of the shadow tiles, per thread.
struct ShadowWork {
  uint64_t rays = 0, tiles = 0, nodes = 0, leaves = 0;
  std::vector<UndecidedRay> undecided;
};

// A point light's shadow rays are traced kBlockTiles x kBlockTiles tiles at a time: one walk of
// the tree, each tile's rays a group with its own frustum, so that the walk near the light is
// shared. A directional light's tiles go one at a time (each tile's anchor is its first sample).
constexpr uint32_t kBlockTiles = 2;

uint32_t blockSide(const tile_kernels::ShadowLight& light) { return light.directional ? 1 : kBlockTiles; }

// One task's state of the shadow tiles: the occluder cache carries over from block to block.
struct ShadowTileState {
  tile_kernels::OccluderCache cache;
  tile_kernels::ShadowTile block;  // the block's rays
  tile_kernels::ShadowTile tile;   // one tile's, as gathered
  uint32_t blockPixel[tile_kernels::kTileRays];
  uint32_t tilePixel[tile_kernels::kTileRays];
};

// The mask of the side x side tiles from (x0, y0) of a G-buffer whose triangles are all kNoHit or
// in the scene: 1 on every pixel but the rays the kernel found occluded; the rays it left
// undecided go to work.undecided.
void traceMaskBlock(const TriangleBvh& bvh, const tile_kernels::ShadowLight& light, const GBuffer& gbuffer,
                    uint32_t x0, uint32_t y0, uint32_t side, ShadowTileState& state, uint8_t* mask, ShadowWork& work) {
  using tile_kernels::kGroupAlign;
  static_assert(kBlockTiles * kBlockTiles * kTileSide * kTileSide <= tile_kernels::kTileRays &&
                kBlockTiles * kBlockTiles <= tile_kernels::kMaxGroups);
  tile_kernels::ShadowTile& block = state.block;
  block.count = 0;
  block.groups = 0;
  block.sampleError = 0.0f;
  struct Part {
    uint32_t x0, y0, columns, rows;
  } parts[kBlockTiles * kBlockTiles];
  const auto lightRows = [&](const Part& part) {
    for (uint32_t row = 0; row < part.rows; ++row)
      std::memset(mask + size_t(part.y0 + row) * gbuffer.width + part.x0, 1, part.columns);
  };
  for (uint32_t ty = 0; ty < side; ++ty)
    for (uint32_t tx = 0; tx < side; ++tx) {
      const uint32_t x = x0 + tx * kTileSide, y = y0 + ty * kTileSide;
      if (x >= gbuffer.width || y >= gbuffer.height) continue;
      const Part part{x, y, std::min(kTileSide, gbuffer.width - x), std::min(kTileSide, gbuffer.height - y)};
      tile_kernels::ShadowTile& tile = state.tile;
      tile_kernels::gatherShadowTile(gbuffer.position.data(), gbuffer.triangle.data(), gbuffer.width, gbuffer.height,
                                     x, y, light, bvh.duplicateClass(), tile, state.tilePixel);
      if (tile.count == 0) {
        lightRows(part);
        continue;
      }
      // The tile's rays and their padding up to kGroupAlign, from the next multiple of it (of 64
      // for a whole tile, whose bits are then one word). Tile k starts at most at 64 k.
      const uint32_t align = tile.count == 64 ? 64 : kGroupAlign;
      const uint32_t first = (block.count + align - 1) / align * align;
      const uint32_t lanes = (tile.count + kGroupAlign - 1) / kGroupAlign * kGroupAlign;
      for (uint32_t i = block.count; i < first; ++i) {
        block.qx[i] = block.qy[i] = block.qz[i] = 0.0f;
        block.own[i] = TriangleBvh::kNoTriangle;
      }
      std::memcpy(block.qx + first, tile.qx, lanes * sizeof(float));
      std::memcpy(block.qy + first, tile.qy, lanes * sizeof(float));
      std::memcpy(block.qz + first, tile.qz, lanes * sizeof(float));
      std::memcpy(block.own + first, tile.own, lanes * sizeof(uint32_t));
      std::memcpy(state.blockPixel + first, state.tilePixel, tile.count * sizeof(uint32_t));
      std::memcpy(block.anchor, tile.anchor, sizeof block.anchor);
      block.sampleError = std::max(block.sampleError, tile.sampleError);
      block.groupFirst[block.groups] = first;
      block.groupRays[block.groups] = tile.count;
      parts[block.groups++] = part;
      block.count = first + tile.count;
    }
  if (block.groups == 0) return;
  tile_kernels::ShadowTileResult result;
  tile_kernels::traceShadowTile(bvh, light, block, state.cache, result);
  work.tiles += block.groups;
  work.nodes += result.nodesVisited;
  work.leaves += result.leavesVisited;
  static_assert(kTileSide == 8 && std::endian::native == std::endian::little);
  for (uint32_t g = 0; g < block.groups; ++g) {
    const Part& part = parts[g];
    const uint32_t first = block.groupFirst[g], rays = block.groupRays[g];
    work.rays += rays;
    if (rays == 64) {
      // Every pixel a ray, in row order: row r's rays are bits 8r.. of the group's word, each
      // row's eight bytes (1: lit) made from its eight bits at once.
      for (uint32_t row = 0; row < kTileSide; ++row) {
        const uint64_t lit = ~(result.occluded.word[first / 64] >> (8 * row)) & 0xffu;
        const uint64_t bytes =
            ((((lit * 0x0101010101010101ull) & 0x8040201008040201ull) + 0x7f7f7f7f7f7f7f7full) >> 7) &
            0x0101010101010101ull;
        std::memcpy(mask + size_t(part.y0 + row) * gbuffer.width + part.x0, &bytes, sizeof bytes);
      }
    } else {
      lightRows(part);
      for (uint32_t i = first; i < first + rays; ++i)
        if (result.occluded.test(i)) mask[state.blockPixel[i]] = 0;
    }
  }
  if (!result.undecided.any()) return;
  for (uint32_t g = 0; g < block.groups; ++g)
    for (uint32_t i = block.groupFirst[g]; i < block.groupFirst[g] + block.groupRays[g]; ++i) {
      if (!result.undecided.test(i)) continue;
      UndecidedRay ray;
      ray.pixel = state.blockPixel[i];
      ray.overflow = result.overflow.test(i);
      for (uint32_t p = 0; p < result.pairCount; ++p)
        if (result.pairRay[p] == i) ray.triangles.push_back(result.pairTriangle[p]);
      std::sort(ray.triangles.begin(), ray.triangles.end());
      ray.triangles.erase(std::unique(ray.triangles.begin(), ray.triangles.end()), ray.triangles.end());
      work.undecided.push_back(std::move(ray));
    }
}

}  // namespace

struct TileTracer::Impl {
  Scene scene;  // positions and triangles only
  TriangleBvh bvh;
  std::vector<float> faceNormal, unitNormal;  // 3 per triangle
  std::vector<uint8_t> zeroLength;
  // exactShadowMask() for the lights the tiles do not take, made on first use.
  mutable std::once_flag embreeOnce, refereeOnce;
  mutable std::unique_ptr<EmbreeScene> embree;
  mutable std::unique_ptr<ExactReferee> exactReferee;

  explicit Impl(const Scene& s) : scene(withoutMaterials(s)), bvh(scene) {
    const size_t count = scene.triangles.size();
    faceNormal.resize(3 * count);
    unitNormal.resize(3 * count);
    zeroLength.resize(count);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, count, 1 << 14), [&](const auto& r) {
      for (size_t t = r.begin(); t != r.end(); ++t) {
        const glm::uvec3 v = scene.triangles[t];
        const glm::vec3 a = scene.positions[v.x], b = scene.positions[v.y], c = scene.positions[v.z];
        // As facingNormal() makes them.
        const glm::vec3 n = glm::cross(b - a, c - a);
        const float length = glm::length(n);
        zeroLength[t] = !(length > 0.0f);
        const glm::vec3 u = zeroLength[t] ? glm::vec3(0.0f) : n / length;
        for (int k = 0; k < 3; ++k) faceNormal[3 * t + k] = n[k], unitNormal[3 * t + k] = u[k];
      }
    });
  }

  static Scene withoutMaterials(const Scene& s) {
    Scene copy;
    copy.positions = s.positions;
    copy.triangles = s.triangles;
    return copy;
  }

  const EmbreeScene& reference() const {
    std::call_once(embreeOnce, [&] { embree = std::make_unique<EmbreeScene>(scene); });
    return *embree;
  }
  const ExactReferee& referee() const {
    std::call_once(refereeOnce, [&] { exactReferee = std::make_unique<ExactReferee>(scene); });
    return *exactReferee;
  }

  PairInput pair(const glm::vec3& origin, const glm::vec3& direction, uint32_t own, uint32_t occluder,
                 const glm::vec4& light) const {
    PairInput p;
    p.origin = origin;
    p.direction = direction;
    for (int k = 0; k < 3; ++k) {
      p.own[k] = scene.positions[scene.triangles[own][k]];
      p.occluder[k] = scene.positions[scene.triangles[occluder][k]];
    }
    p.light = light;
    return p;
  }

  // Whether any of `triangles` occludes the sample; `exact` set where double precision could not
  // decide a pair.
  bool occludedByAny(const PairInput& base, const std::vector<uint32_t>& triangles, uint32_t own,
                     const glm::vec4& light, bool& exact) const {
    for (const uint32_t t : triangles) {
      PairInput p = pair(base.origin, base.direction, own, t, light);
      const PairDecision d = decidePairInDouble(p);
      if (d == PairDecision::Occluding) return true;
      if (d == PairDecision::Undecided) {
        exact = true;
        if (decidePairExactly(p)) return true;
      }
    }
    return false;
  }

  // `out` sized for a width x height G-buffer as traceGBuffer() sizes it; its pixel count.
  static size_t sizeGBuffer(uint32_t width, uint32_t height, GBuffer& out) {
    const size_t pixels = size_t(width) * height;
    out.width = width;
    out.height = height;
    if (out.position.size() != pixels) out.position.assign(pixels, glm::vec3(0.0f));
    if (out.normal.size() != pixels) out.normal.assign(pixels, glm::vec3(0.0f));
    if (out.triangle.size() != pixels) out.triangle.assign(pixels, GBuffer::kNoHit);
    return pixels;
  }

  // A frame's primary rays by tiles into `out`, sized by sizeGBuffer() and not empty.
  struct GBufferFrame {
    PinholeRays rays;
    tile_kernels::GBufferTileView view;
    tile_kernels::GBufferTarget target;
    uint32_t tilesX = 0, tilesY = 0;
  };

  GBufferFrame gbufferFrame(const Camera& camera, GBuffer& out) const {
    const uint32_t width = out.width, height = out.height;
    GBufferFrame frame{PinholeRays(camera, width, height), {}, {}, 0, 0};
    tile_kernels::GBufferTileView& view = frame.view;
    for (int k = 0; k < 3; ++k) {
      view.origin[k] = frame.rays.origin()[k];
      view.forward[k] = frame.rays.forward()[k];
      view.right[k] = frame.rays.right()[k];
      view.up[k] = frame.rays.up()[k];
    }
    view.pixelScale = frame.rays.pixelScale();
    view.halfWidth = frame.rays.halfWidth();
    view.halfHeight = frame.rays.halfHeight();
    view.width = width;
    view.height = height;
    frame.target.position = out.position.data();
    frame.target.normal = out.normal.data();
    frame.target.triangle = out.triangle.data();
    frame.target.faceNormal = faceNormal.data();
    frame.target.unitNormal = unitNormal.data();
    frame.target.zeroLength = zeroLength.data();
    frame.tilesX = (width + kTileSide - 1) / kTileSide;
    frame.tilesY = (height + kTileSide - 1) / kTileSide;
    return frame;
  }

  // The G-buffer samples of one tile, the ones the vectors leave finished in scalar code.
  void traceGBufferTile(const GBufferFrame& frame, uint32_t tile, GBuffer& out,
                        tile_kernels::TileCounters& counters) const {
    tile_kernels::GBufferTileLeftovers leftovers;
    tile_kernels::traceGBufferTile(bvh, frame.view, tile % frame.tilesX * kTileSide, tile / frame.tilesX * kTileSide,
                                   frame.target, leftovers, counters);
    for (uint32_t i = 0; i < leftovers.count; ++i) {
      const uint32_t pixel = leftovers.pixel[i];
      const glm::uvec3 v = scene.triangles[out.triangle[pixel]];
      const glm::vec3 a = scene.positions[v.x], b = scene.positions[v.y], c = scene.positions[v.z];
      const glm::vec3 d(leftovers.direction[i][0], leftovers.direction[i][1], leftovers.direction[i][2]);
      out.position[pixel] = samplePosition(frame.rays.origin(), d, a, b, c);
      out.normal[pixel] = facingNormal(a, b, c, d);
    }
  }

  // Adds the shadow tiles' work to `stats`.
  static void addWork(tbb::enumerable_thread_specific<ShadowWork>& workByThread, TileShadowStats& stats) {
    for (const ShadowWork& w : workByThread) {
      stats.rays += w.rays;
      stats.tiles += w.tiles;
      stats.nodes += w.nodes;
      stats.leaves += w.leaves;
    }
  }

  // The rays the tiles left undecided, by their undecided triangles in double and then exactly;
  // sets stats.undecided and stats.redecided.
  void decideUndecided(tbb::enumerable_thread_specific<ShadowWork>& workByThread, const GBuffer& gbuffer,
                       const PinholeRays& rays, const TiledLight& light, std::vector<uint8_t>& mask,
                       TileShadowStats& stats) const {
    std::vector<UndecidedRay> all;
    for (ShadowWork& w : workByThread)
      all.insert(all.end(), std::make_move_iterator(w.undecided.begin()), std::make_move_iterator(w.undecided.end()));
    stats.undecided = all.size();
    const uint32_t width = gbuffer.width;
    const uint32_t triangleCount = uint32_t(scene.triangles.size());
    std::atomic<uint64_t> exact{0};
    tbb::parallel_for(tbb::blocked_range<size_t>(0, all.size(), 16), [&](const auto& range) {
      // The double decisions' bounds assume IEEE's default mode (no flush to zero).
      const ScopedNearestRounding nearest;
      for (size_t r = range.begin(); r != range.end(); ++r) {
        UndecidedRay& ray = all[r];
        const uint32_t x = ray.pixel % width, y = ray.pixel / width;
        const uint32_t own = gbuffer.triangle[ray.pixel];
        if (ray.overflow) {
          // Alone, the ray keeps every undecided pair the kernel finds.
          tile_kernels::ShadowTile single;
          const glm::vec3 p = gbuffer.position[ray.pixel];
          single.count = 1;
          const glm::vec3 anchor = light.shadow.directional ? p : light.point;
          for (int k = 0; k < 3; ++k) single.anchor[k] = anchor[k];
          single.qx[0] = p.x - anchor.x, single.qy[0] = p.y - anchor.y, single.qz[0] = p.z - anchor.z;
          single.own[0] = bvh.duplicateClass()[own];
          for (uint32_t i = 1; i < 16; ++i) single.qx[i] = single.qy[i] = single.qz[i] = 0.0f, single.own[i] = 0;
          single.sampleError = sampleUlp(p);
          tile_kernels::OccluderCache none;
          tile_kernels::ShadowTileResult result;
          tile_kernels::traceShadowTile(bvh, light.shadow, single, none, result);
          if (result.occluded.test(0)) {
            mask[ray.pixel] = 0;
            continue;
          }
          ray.triangles.assign(result.pairTriangle, result.pairTriangle + result.pairCount);
          if (result.overflow.test(0)) {
            // More undecided triangles than a tile keeps: every triangle of the scene.
            ray.triangles.clear();
            for (uint32_t t = 0; t < triangleCount; ++t)
              if (bvh.duplicateClass()[t] == t && t != bvh.duplicateClass()[own]) ray.triangles.push_back(t);
          }
        }
        const PairInput base =
            pair(rays.origin(), rays.direction(float(x) + 0.5f, float(y) + 0.5f), own, own, light.pair);
        std::vector<uint32_t> others;
        for (const uint32_t t : ray.triangles)
          if (bvh.duplicateClass()[t] != bvh.duplicateClass()[own]) others.push_back(t);
        bool needed = false;
        if (occludedByAny(base, others, own, light.pair, needed)) mask[ray.pixel] = 0;
        exact += needed;
      }
    });
    stats.redecided = exact;
  }
};

TileTracer::TileTracer(const Scene& scene) : impl_(std::make_unique<Impl>(scene)) {}
TileTracer::~TileTracer() = default;

double TileTracer::buildSeconds() const { return impl_->bvh.buildSeconds(); }

void TileTracer::traceGBuffer(const Camera& camera, uint32_t width, uint32_t height, GBuffer& out) const {
  if (Impl::sizeGBuffer(width, height, out) == 0) return;
  const Impl::GBufferFrame frame = impl_->gbufferFrame(camera, out);
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, frame.tilesX * frame.tilesY, kTilesPerTask), [&](const auto& range) {
    const ScopedFlushDenormals flushDenormals;
    tile_kernels::TileCounters counters;
    for (uint32_t tile = range.begin(); tile != range.end(); ++tile) impl_->traceGBufferTile(frame, tile, out, counters);
  });
}

void TileTracer::traceShadowMask(const GBuffer& gbuffer, const Camera& camera, const glm::vec4& light,
                                 std::vector<uint8_t>& mask, TileShadowStats* stats) const {
  const auto start = std::chrono::steady_clock::now();
  const size_t pixels = size_t(gbuffer.width) * gbuffer.height;
  if (gbuffer.position.size() != pixels || gbuffer.triangle.size() != pixels)
    throw std::invalid_argument(fmt::format("TileTracer::traceShadowMask: {}x{} G-buffer holds {} positions, {} "
                                            "triangles",
                                            gbuffer.width, gbuffer.height, gbuffer.position.size(),
                                            gbuffer.triangle.size()));
  const uint32_t triangleCount = uint32_t(impl_->scene.triangles.size());
  const size_t badPixel = firstUnknownTriangle(gbuffer.triangle, triangleCount);
  if (badPixel < pixels)
    throw std::invalid_argument(fmt::format("TileTracer::traceShadowMask: pixel {} lies on triangle {}, scene has {}",
                                            badPixel, gbuffer.triangle[badPixel], triangleCount));
  if (mask.size() != pixels) mask.resize(pixels);
  TileShadowStats local;
  const TiledLight tiles = tiledLight(light);
  if (impl_->bvh.empty()) {
    // No triangle can occlude: every sample is lit.
    std::fill(mask.begin(), mask.end(), uint8_t(1));
    for (size_t i = 0; i < pixels; ++i) local.rays += gbuffer.triangle[i] != GBuffer::kNoHit;
  } else if (!tiles.tiled) {
    ExactShadowMask exact = exactShadowMask(impl_->reference(), impl_->referee(), camera, gbuffer, light);
    mask = std::move(exact.mask);
    local.rays = exact.trace.rays;
    local.undecided = exact.redecided;
  } else {
    const uint32_t width = gbuffer.width, height = gbuffer.height;
    const uint32_t side = blockSide(tiles.shadow), blockPixels = side * kTileSide;
    const uint32_t blocksX = (width + blockPixels - 1) / blockPixels, blocksY = (height + blockPixels - 1) / blockPixels;
    tbb::enumerable_thread_specific<ShadowWork> workByThread;
    const uint32_t blocksPerTask = kTilesPerTask / (side * side);
    tbb::parallel_for(tbb::blocked_range<uint32_t>(0, blocksX * blocksY, blocksPerTask), [&](const auto& range) {
      const ScopedFlushDenormals flushDenormals;
      ShadowTileState state;
      ShadowWork& work = workByThread.local();
      for (uint32_t b = range.begin(); b != range.end(); ++b) {
        if (b + 1 < blocksX * blocksY)
          for (uint32_t ty = 0; ty < side; ++ty)
            for (uint32_t tx = 0; tx < side; ++tx)
              prefetchTile(gbuffer, (b + 1) % blocksX * blockPixels + tx * kTileSide,
                           (b + 1) / blocksX * blockPixels + ty * kTileSide);
        traceMaskBlock(impl_->bvh, tiles.shadow, gbuffer, b % blocksX * blockPixels, b / blocksX * blockPixels, side,
                       state, mask.data(), work);
      }
    });
    Impl::addWork(workByThread, local);
    impl_->decideUndecided(workByThread, gbuffer, PinholeRays(camera, width, height), tiles, mask, local);
  }
  local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  local.raysPerSecond = local.seconds > 0.0 ? double(local.rays) / local.seconds : 0.0;
  if (stats) *stats = local;
}

void TileTracer::traceFrame(const Camera& camera, uint32_t width, uint32_t height, const glm::vec4& light,
                            GBuffer& gbuffer, std::vector<uint8_t>& mask, TileShadowStats* stats) const {
  const TiledLight tiles = tiledLight(light);
  if (!tiles.tiled || impl_->bvh.empty() || size_t(width) * height == 0) {
    traceGBuffer(camera, width, height, gbuffer);
    traceShadowMask(gbuffer, camera, light, mask, stats);
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  Impl::sizeGBuffer(width, height, gbuffer);
  const Impl::GBufferFrame frame = impl_->gbufferFrame(camera, gbuffer);
  if (mask.size() != gbuffer.triangle.size()) mask.resize(gbuffer.triangle.size());
  tbb::enumerable_thread_specific<ShadowWork> workByThread;
  const uint32_t side = blockSide(tiles.shadow);
  const uint32_t blocksX = (frame.tilesX + side - 1) / side, blocksY = (frame.tilesY + side - 1) / side;
  const uint32_t blocksPerTask = kTilesPerTask / (side * side);
  tbb::parallel_for(tbb::blocked_range<uint32_t>(0, blocksX * blocksY, blocksPerTask), [&](const auto& range) {
    const ScopedFlushDenormals flushDenormals;
    tile_kernels::TileCounters counters;
    ShadowTileState state;
    ShadowWork& work = workByThread.local();
    for (uint32_t b = range.begin(); b != range.end(); ++b) {
      const uint32_t bx = b % blocksX * side, by = b / blocksX * side;
      for (uint32_t ty = by; ty < std::min(by + side, frame.tilesY); ++ty)
        for (uint32_t tx = bx; tx < std::min(bx + side, frame.tilesX); ++tx)
          impl_->traceGBufferTile(frame, ty * frame.tilesX + tx, gbuffer, counters);
      traceMaskBlock(impl_->bvh, tiles.shadow, gbuffer, bx * kTileSide, by * kTileSide, side, state, mask.data(), work);
    }
  });
  TileShadowStats local;
  Impl::addWork(workByThread, local);
  impl_->decideUndecided(workByThread, gbuffer, frame.rays, tiles, mask, local);
  local.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  local.raysPerSecond = local.seconds > 0.0 ? double(local.rays) / local.seconds : 0.0;
  if (stats) *stats = local;
}

}  // namespace sombra
