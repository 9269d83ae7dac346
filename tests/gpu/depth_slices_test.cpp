// cptsv's depth clustering stays as tight at 4096x4096 and 8192x8192 as at 1920x1080 (the thesis'
// Sec. 8.3.7: with its 10-bit depth field every sample beyond the 1023rd slice falls into the
// farthest cluster from 4096 rows on). On the CPU, over a synthetic view: a ground plane whose
// depth grows exponentially up the screen from 0.2 to 90, every other pixel (a checker) on a
// second layer at 0.6 of that depth, so that each 8x8 tile holds two surfaces that a good
// clustering keeps apart; camera near 0.1, far 100, 50 degrees vertical field of view.
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "sombra/gpu/depth_slices.hpp"

namespace sombra {
namespace {

constexpr float kNear = 0.1f;
constexpr float kFar = 100.0f;
constexpr float kFovY = 50.0f * 3.14159265f / 180.0f;
constexpr uint32_t kTile = 8;
constexpr uint32_t kThesisSlices = 1u << 10;

struct Clustering {
  double farthestShare = 0;  // of the samples, in the last slice
  double meanExtent = 0;     // per sample, the depth extent of its cluster over its nearest depth
};

float depthAt(uint32_t x, uint32_t y, uint32_t width, uint32_t height) {
  const float v = (float(y) + 0.5f) / float(height);
  const float ground = 0.2f * std::pow(450.0f, v) * (1.0f + 0.1f * float(x) / float(width));
  return ((x ^ y) & 1u) ? 0.6f * ground : ground;
}

// Over about 240 x 135 tiles spread evenly over the view; `slices` limits the slice index as the
// thesis' key field does (0: no limit).
Clustering clustering(uint32_t width, uint32_t height, uint32_t slices) {
  const gpu::DepthSlicing slicing = gpu::depthSlicing(kNear, kFar, kFovY, height, kTile);
  const uint32_t last = slices > 0 ? std::min(slices, slicing.count) - 1 : slicing.count - 1;
  const uint32_t strideX = std::max(1u, width / kTile / 240), strideY = std::max(1u, height / kTile / 135);
  uint64_t samples = 0, farthest = 0;
  double extent = 0;
  for (uint32_t ty = 0; ty < height / kTile; ty += strideY)
    for (uint32_t tx = 0; tx < width / kTile; tx += strideX) {
      std::map<uint32_t, std::pair<float, float>> clusters;
      std::vector<uint32_t> members;
      for (uint32_t y = ty * kTile; y < (ty + 1) * kTile; ++y)
        for (uint32_t x = tx * kTile; x < (tx + 1) * kTile; ++x) {
          const float depth = depthAt(x, y, width, height);
          const uint32_t slice = std::min(gpu::depthSlice(slicing, depth), last);
          auto [it, fresh] = clusters.try_emplace(slice, depth, depth);
          it->second = {std::min(it->second.first, depth), std::max(it->second.second, depth)};
          members.push_back(slice);
        }
      for (const uint32_t slice : members) {
        const auto [lo, hi] = clusters.at(slice);
        extent += (hi - lo) / lo;
        farthest += slice == last;
      }
      samples += members.size();
    }
  return {double(farthest) / double(samples), extent / double(samples)};
}

TEST(DepthSlices, ClustersStayTightUpTo8192x8192) {
  const Clustering hd = clustering(1920, 1080, 0);
  EXPECT_LT(hd.farthestShare, 0.01);
  EXPECT_LT(hd.meanExtent, 0.05);
  for (const uint32_t side : {4096u, 8192u}) {
    SCOPED_TRACE(side);
    const Clustering c = clustering(side, side, 0);
    EXPECT_LE(c.farthestShare, std::max(2.0 * hd.farthestShare, 0.01));
    EXPECT_LE(c.meanExtent, 1.1 * hd.meanExtent);
  }
}

// The thesis' 10-bit slice field is enough at 1920x1080 and collapses at 4096x4096: what the
// test above would see without the resolution-derived slice count.
TEST(DepthSlices, TheThesisTenBitFieldCollapsesAt4096) {
  const Clustering hd = clustering(1920, 1080, kThesisSlices);
  const Clustering ours = clustering(1920, 1080, 0);
  EXPECT_DOUBLE_EQ(hd.farthestShare, ours.farthestShare);
  EXPECT_DOUBLE_EQ(hd.meanExtent, ours.meanExtent);
  const Clustering k4 = clustering(4096, 4096, kThesisSlices);
  EXPECT_GT(k4.farthestShare, 0.5);
  EXPECT_GT(k4.meanExtent, 10.0 * hd.meanExtent);
}

TEST(DepthSlices, SliceCountFollowsTheResolutionAndIsBounded) {
  const gpu::DepthSlicing hd = gpu::depthSlicing(kNear, kFar, kFovY, 1080, kTile);
  const gpu::DepthSlicing k8 = gpu::depthSlicing(kNear, kFar, kFovY, 8192, kTile);
  EXPECT_LT(hd.count, kThesisSlices);
  EXPECT_GT(k8.count, 7 * hd.count);
  EXPECT_EQ(gpu::depthSlice(k8, kNear), 0u);
  EXPECT_EQ(gpu::depthSlice(k8, 0.5f * kNear), 0u);
  EXPECT_EQ(gpu::depthSlice(k8, kFar), k8.count - 1);
  const gpu::DepthSlicing extreme = gpu::depthSlicing(1e-6f, 1e6f, kFovY, 8192, 1);
  EXPECT_EQ(extreme.count, gpu::kMaxDepthSlices);
  EXPECT_EQ(gpu::depthSlice(extreme, 1e6f), gpu::kMaxDepthSlices - 1);
  EXPECT_LT(gpu::depthSlice(extreme, 1.0f), gpu::kMaxDepthSlices - 1);
}

}  // namespace
}  // namespace sombra
