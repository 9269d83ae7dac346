// The tile tracer's shadow kernel (core/src/reference/tile_kernels.hpp) on hand-made tiles: every
// ray's sign bounds cover that ray, whichever vector of the tile it lies in.
#include "tile_kernels.hpp"

#include <cstdint>
#include <random>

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

}  // namespace
}  // namespace sombra
