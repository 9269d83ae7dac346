// ptsv's own contracts besides exactness (the exactness suites cover that): the mask does not
// depend on the branching factor of the view-sample hierarchy, on the size of its queues, nor on
// how many lights share its frame, and a branching factor it does not have is an input error;
// ptsv and cptsv leave out the triangles a light's closed parts drop, with the same mask.
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "closed_part_views.hpp"
#include "gpu_test_renderer.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/reference_comparison.hpp"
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

// The (triangle, cell) classifications of every level, the root's included.
double cellTests(const std::map<std::string, double>& counts, const std::string& method) {
  double n = 0;
  for (const auto& [key, value] : counts)
    if (key.rfind(method + "_cell_tests_level", 0) == 0) n += value;
  return n;
}

// ptsv and cptsv make no frustum for a triangle its closed part drops: the referee's mask away from
// shadow boundaries and, bit for bit, the mask of traversing every triangle, with fewer
// triangle-cell tests, for a point light outside the spheres, one inside a sphere (its part keeps
// the triangles facing away) and a directional light.
TEST(GpuPtsv, ClosedPartsKeepTheMaskWithFewerTests) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  const ExactReferee referee(scene);
  for (const char* method : {"ptsv", "cptsv"}) {
    gpu::MethodOptions off = test::singleFrame(method);
    off.viewSamples.closedParts = false;
    const gpu::MethodOptions on = test::singleFrame(method);
    ASSERT_TRUE(on.viewSamples.closedParts);
    for (const glm::vec4& light : test::closedPartLights(scene)) {
      SCOPED_TRACE(testing::Message() << method << ", light " << light.x << "," << light.y << "," << light.z << ","
                                      << light.w);
      const gpu::FrameView view{scene.camera, {light}};
      const gpu::Rendering all = renderer.render(scene, kWidth, kHeight, off, view);
      const gpu::Rendering dropped = renderer.render(scene, kWidth, kHeight, on, view);
      uint64_t shadowed = 0;
      for (size_t i = 0; i < all.masks.front().size(); ++i)
        shadowed += all.gbuffer.triangle[i] != GBuffer::kNoHit && !all.masks.front()[i];
      EXPECT_GT(shadowed, 0u);
      EXPECT_EQ(compareMasks(kWidth, kHeight, all.masks.front(), dropped.masks.front()).differing, 0u);
      const ReferenceComparison m =
          compareWithReference(referee, scene.camera, light, dropped.gbuffer, dropped.masks.front());
      EXPECT_TRUE(m.elsewhere.empty()) << m.elsewhere.size() << " samples differ away from a shadow boundary";
      const std::map<std::string, double> fewer = test::frameWorkCounts(renderer, scene, kWidth, kHeight, on, view),
                                          every = test::frameWorkCounts(renderer, scene, kWidth, kHeight, off, view);
      EXPECT_GT(cellTests(fewer, method), 0.0);
      EXPECT_LT(cellTests(fewer, method), cellTests(every, method));
    }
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
