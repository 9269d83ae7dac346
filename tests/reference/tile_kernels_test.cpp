// The tile tracer's shadow kernel (core/src/reference/tile_kernels.hpp) on hand-made tiles: every
// ray's sign bounds cover that ray, whichever vector of the tile it lies in; a tile of several
// groups decides each ray as it would alone.
#include "tile_kernels.hpp"

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "triangle_bvh.hpp"

namespace sombra {
namespace {

TEST(TileKernels, BoundsCoverTheLargestRaysOfTheTile) {
  // A light at the origin under a random quad near y = 1 split along a diagonal. The tile's first
  // 16 rays end just beyond the quad's middle (|q| about 2); the other 48 end 256 to 2048 times
  // farther, at 2^k times a corner, so that each passes exactly through a corner, on the closed
  // triangles' boundary: they are occluded, the float signs of two edge functions are rounding
  // alone, and a bound made from a smaller |q| than theirs would decide some of them lit.
  std::mt19937 random(5u);
  std::uniform_real_distribution<float> jitter(-0.3f, 0.3f), small(-1e-3f, 1e-3f);
  uint64_t undecided = 0;
  for (int trial = 0; trial < 100; ++trial) {
    Scene scene;
    scene.positions = {{-1.0f + jitter(random), 1.0f + 0.1f * jitter(random), -1.0f + jitter(random)},
                       {1.0f + jitter(random), 1.0f + 0.1f * jitter(random), -1.0f + jitter(random)},
                       {1.0f + jitter(random), 1.0f + 0.1f * jitter(random), 1.0f + jitter(random)},
                       {-1.0f + jitter(random), 1.0f + 0.1f * jitter(random), 1.0f + jitter(random)}};
    scene.triangles = {{0, 1, 2}, {0, 2, 3}};
    const TriangleBvh bvh(scene);
    tile_kernels::ShadowLight light;
    tile_kernels::ShadowTile tile;
    tile.count = 64;
    for (uint32_t i = 0; i < 64; ++i) {
      glm::vec3 q;
      if (i < 16) {
        q = glm::vec3(small(random), 2.0f, small(random));
      } else {
        const glm::vec3& corner = scene.positions[i % 4];
        q = std::ldexp(1.0f, 8 + int(i / 4) % 4) * corner;  // exact: a power of 2
      }
      tile.qx[i] = q.x, tile.qy[i] = q.y, tile.qz[i] = q.z;
      tile.own[i] = TriangleBvh::kNoTriangle;
    }
    tile_kernels::OccluderCache cache;
    tile_kernels::ShadowTileResult result;
    tile_kernels::traceShadowTile(bvh, light, tile, cache, result);
    for (uint32_t i = 0; i < 64; ++i) {
      ASSERT_TRUE(result.occluded.test(i) || result.undecided.test(i))
          << "trial " << trial << ", ray " << i << " to (" << tile.qx[i] << ", " << tile.qy[i] << ", " << tile.qz[i]
          << ") decided lit";
      if (i >= 16) undecided += result.undecided.test(i);
    }
  }
  EXPECT_GT(undecided, 0u);
}

TEST(TileKernels, GroupsDecideEachRayOfTheirOwn) {
  // An 8x8 grid of small triangles at y = 1, 0.25 apart; each ray crosses y = 1 at a triangle's
  // centroid (occluded) or midway between four triangles (lit, 0.045 from the nearest edge), far
  // from every bound. Four groups of 5, 37, 16 and 64 rays, padding between them, each group's
  // rays over its own quadrant of the grid, so that each group's frustum misses the others'
  // triangles; a point light at the origin, and a directional one straight up from samples at
  // y = 0.
  Scene scene;
  std::vector<glm::vec3> centroids;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      const glm::vec3 c(-0.875f + 0.25f * float(i), 1.0f, -0.875f + 0.25f * float(j));
      const uint32_t first = uint32_t(scene.positions.size());
      scene.positions.push_back(c + glm::vec3(-0.08f, 0.0f, -0.05f));
      scene.positions.push_back(c + glm::vec3(0.08f, 0.0f, -0.05f));
      scene.positions.push_back(c + glm::vec3(0.0f, 0.0f, 0.09f));
      scene.triangles.push_back({first, first + 1, first + 2});
      centroids.push_back(c + glm::vec3(0.0f, 0.0f, -0.05f / 3.0f));
    }
  const TriangleBvh bvh(scene);
  const uint32_t first[4] = {0, 16, 80, 112}, rays[4] = {5, 37, 16, 64};
  std::mt19937 random(7u);
  for (const bool directional : {false, true}) {
    SCOPED_TRACE(directional ? "directional" : "point");
    tile_kernels::ShadowLight light;
    light.directional = directional;
    light.direction[1] = 1.0f;
    tile_kernels::ShadowTile tile;
    for (uint32_t i = 0; i < tile_kernels::kTileRays; ++i) {
      tile.qx[i] = tile.qy[i] = tile.qz[i] = 0.0f;
      tile.own[i] = TriangleBvh::kNoTriangle;
    }
    std::vector<int> expected(tile_kernels::kTileRays, -1);  // 1 occluded, 0 lit, -1 padding
    tile.groups = 4;
    for (uint32_t g = 0; g < 4; ++g) {
      tile.groupFirst[g] = first[g];
      tile.groupRays[g] = rays[g];
      for (uint32_t r = first[g]; r < first[g] + rays[g]; ++r) {
        // A cell of group g's quadrant; a centroid or, except in the last row and column, the
        // point between four cells.
        const int i = 4 * int(g % 2) + int(random() % 4), j = 4 * int(g / 2) + int(random() % 4);
        const bool occluded = (random() % 2 == 0) || i == 7 || j == 7;
        const glm::vec3 crossing =
            occluded ? centroids[size_t(8 * i + j)]
                     : glm::vec3(-0.75f + 0.25f * float(i), 1.0f, -0.75f + 0.25f * float(j));
        // Point light: the sample beyond the grid at y = 2. Directional: below it at y = 0.
        const glm::vec3 sample = directional ? glm::vec3(crossing.x, 0.0f, crossing.z) : 2.0f * crossing;
        if (r == first[0]) std::copy(&sample.x, &sample.x + 3, tile.anchor);
        const glm::vec3 anchor = directional ? glm::vec3(tile.anchor[0], tile.anchor[1], tile.anchor[2]) : glm::vec3(0.0f);
        tile.qx[r] = sample.x - anchor.x, tile.qy[r] = sample.y - anchor.y, tile.qz[r] = sample.z - anchor.z;
        expected[r] = occluded;
      }
    }
    tile.count = first[3] + rays[3];
    tile_kernels::OccluderCache cache;
    tile_kernels::ShadowTileResult result;
    tile_kernels::traceShadowTile(bvh, light, tile, cache, result);
    for (uint32_t r = 0; r < tile_kernels::kTileRays; ++r) {
      EXPECT_FALSE(result.undecided.test(r)) << "ray " << r;
      EXPECT_EQ(int(result.occluded.test(r)), std::max(expected[r], 0)) << "ray " << r;
    }
  }
}

}  // namespace
}  // namespace sombra
