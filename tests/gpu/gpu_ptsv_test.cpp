// ptsv's own contracts besides exactness (the exactness suites cover that): the mask does not
// depend on the branching factor of the view-sample hierarchy, on the size of its queues, nor on
// how many lights share its frame, and a branching factor it does not have is an input error.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 128;
constexpr uint32_t kHeight = 96;

gpu::MethodOptions ptsv(uint32_t branching, uint32_t queuePairs = 0) {
  gpu::MethodOptions options = test::singleFrame("ptsv");
  options.viewSamples.branching = branching;
  options.testHooks.ptsvQueuePairs = queuePairs;
  return options;
}

// B = 8, 16, 32 and 64 give other tile shapes, level counts and work groups (64 / B pairs each),
// and queues of a single pair send nearly all the work down the depth-first path of a full queue:
// the same mask, bit for bit, with point and directional lights, on the tie-heavy cube-edge too.
TEST(GpuPtsv, MaskDoesNotDependOnTheBranchingFactor) {
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const char* spec : {"cube-edge", "spheres:3x3:segments=16"}) {
    SCOPED_TRACE(spec);
    const Scene scene = loadScene(spec);
    const gpu::FrameView view{scene.camera, {scene.light, glm::vec4(0.4f, 1.0f, 0.3f, 0.0f)}};
    const gpu::Rendering first = renderer.render(scene, kWidth, kHeight, ptsv(8), view);
    ASSERT_EQ(first.masks.size(), 2u);
    uint64_t shadowed = 0;
    for (const auto& mask : first.masks)
      for (size_t i = 0; i < mask.size(); ++i) shadowed += first.gbuffer.triangle[i] != GBuffer::kNoHit && !mask[i];
    EXPECT_GT(shadowed, 0u);
    for (const uint32_t branching : {8u, 16u, 32u, 64u})
      for (const uint32_t queuePairs : {0u, 1u}) {
        if (branching == 8 && queuePairs == 0) continue;
        SCOPED_TRACE(testing::Message() << "B " << branching << ", queue pairs " << queuePairs);
        const gpu::Rendering other = renderer.render(scene, kWidth, kHeight, ptsv(branching, queuePairs), view);
        for (size_t light = 0; light < view.lights.size(); ++light)
          EXPECT_EQ(compareMasks(kWidth, kHeight, first.masks[light], other.masks[light]).differing, 0u) << light;
      }
    // The second light of a frame reuses the first one's hierarchy.
    const gpu::Rendering alone =
        renderer.render(scene, kWidth, kHeight, ptsv(32), gpu::FrameView{scene.camera, {view.lights[1]}});
    EXPECT_EQ(compareMasks(kWidth, kHeight, first.masks[1], alone.masks.front()).differing, 0u);
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuPtsv, BranchingFactorIsCheckedAndTakenByPtsvOnly) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("cube-edge");
  gpu::MethodOptions cssv = test::singleFrame("cssv");
  cssv.viewSamples.branching = 8;
  for (const gpu::MethodOptions& options : {ptsv(12), cssv}) {
    try {
      renderer.render(scene, kWidth, kHeight, options);
      ADD_FAILURE() << gpu::methodName(options.method) << " rendered with branching " << options.viewSamples.branching;
    } catch (const gpu::OptionError& e) {
      EXPECT_EQ(e.option(), gpu::MethodOption::PtsvBranching) << e.what();
    }
  }
  test::expectNoValidationErrors(renderer);
}

}  // namespace
}  // namespace sombra
