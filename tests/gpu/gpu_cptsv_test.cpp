// cptsv's own contracts besides exactness (the exactness suites cover that): its depth clusters
// only shortcut ptsv's decisions, so its mask is ptsv's bit for bit whatever the branching factor,
// the cluster layout (dense, or pooled by the memory reduction, down to a pool that overflows) and
// the queue size; and its memory plan is checked against --memory-budget before allocating.
#include <string>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 128;
constexpr uint32_t kHeight = 96;

gpu::MethodOptions options(const std::string& method, uint32_t branching, const std::string& reduction = "auto",
                           uint32_t queuePairs = 0) {
  gpu::MethodOptions o = test::singleFrame(method);
  o.viewSamples.branching = branching;
  if (method == "cptsv") gpu::setOptionValue(o, gpu::MethodOption::CptsvMemoryReduction, reduction);
  o.testHooks.ptsvQueuePairs = queuePairs;
  return o;
}

// B = 8 and 64 have cells of 8 and 64 samples; a pool of 64 clusters overflows after the first few
// cells, the rest deciding their samples one by one; queues of one pair send nearly all the work
// down the depth-first path.
TEST(GpuCptsv, MaskIsPtsvsWhateverTheBranchingAndClusterLayout) {
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const char* spec : {"cube-edge", "spheres:3x3:segments=16"}) {
    SCOPED_TRACE(spec);
    const Scene scene = loadScene(spec);
    const gpu::FrameView view{scene.camera, {scene.light, glm::vec4(0.4f, 1.0f, 0.3f, 0.0f)}};
    const gpu::Rendering ptsv = renderer.render(scene, kWidth, kHeight, options("ptsv", 32), view);
    ASSERT_EQ(ptsv.masks.size(), 2u);
    for (const uint32_t branching : {8u, 16u, 32u, 64u})
      for (const char* reduction : {"off", "on"}) {
        SCOPED_TRACE(testing::Message() << "B " << branching << ", memory reduction " << reduction);
        const gpu::Rendering cptsv = renderer.render(scene, kWidth, kHeight, options("cptsv", branching, reduction), view);
        for (size_t light = 0; light < view.lights.size(); ++light)
          EXPECT_EQ(compareMasks(kWidth, kHeight, ptsv.masks[light], cptsv.masks[light]).differing, 0u) << light;
      }
    gpu::MethodOptions small = options("cptsv", 16, "on");
    small.testHooks.cptsvPoolClusters = 64;
    for (const gpu::MethodOptions& o : {small, options("cptsv", 16, "off", 1)}) {
      const gpu::Rendering cptsv = renderer.render(scene, kWidth, kHeight, o, view);
      for (size_t light = 0; light < view.lights.size(); ++light)
        EXPECT_EQ(compareMasks(kWidth, kHeight, ptsv.masks[light], cptsv.masks[light]).differing, 0u) << light;
    }
  }
  test::expectNoValidationErrors(renderer);
}

std::string budgetError(gpu::Renderer& renderer, const Scene& scene, gpu::MethodOptions o, uint64_t budgetMiB) {
  o.memoryBudgetMiB = budgetMiB;
  try {
    renderer.render(scene, 256, 256, o);
  } catch (const gpu::OptionError& e) {
    EXPECT_EQ(e.option(), gpu::MethodOption::MemoryBudget) << e.what();
    return e.problem();
  }
  return "";
}

// At 256 x 256 and B = 32 the dense clusters take 3.1 MB (2,048 cells of 32 slots), the pooled ones
// 0.4 MB, the rest about 5.5 MB, mostly the queues.
TEST(GpuCptsv, MemoryPlanIsCheckedAgainstTheBudgetBeforeAllocating) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("cube-edge");
  const std::string tiny = budgetError(renderer, scene, options("cptsv", 32, "on"), 1);
  EXPECT_NE(tiny.find("cptsv needs"), std::string::npos) << tiny;
  EXPECT_NE(tiny.find("for the pooled depth clusters"), std::string::npos) << tiny;
  EXPECT_NE(tiny.find("over the budget of 1 MiB"), std::string::npos) << tiny;
  EXPECT_NE(budgetError(renderer, scene, options("ptsv", 32), 1).find("ptsv needs"), std::string::npos);
  const std::string dense = budgetError(renderer, scene, options("cptsv", 32, "off"), 7);
  EXPECT_NE(dense.find("cptsv-memory-reduction on needs less"), std::string::npos) << dense;
  // auto takes the pool where the dense slots do not fit; on fits too.
  EXPECT_EQ(budgetError(renderer, scene, options("cptsv", 32, "auto"), 7), "");
  EXPECT_EQ(budgetError(renderer, scene, options("cptsv", 32, "on"), 7), "");
  EXPECT_EQ(budgetError(renderer, scene, options("cptsv", 32, "off"), 16), "");
  test::expectNoValidationErrors(renderer);
}

}  // namespace
}  // namespace sombra
