// cptsv's own contracts besides exactness (the exactness suites cover that): its depth clusters
// only shortcut ptsv's decisions, so its mask is ptsv's bit for bit whatever the branching factor,
// the cluster layout (dense, or pooled by the memory reduction, down to a pool that overflows) and
// the queue size; its wedge test culls only boxes outside the frustum; and its memory plan is
// checked against --memory-budget before allocating.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "reference/hand_scenes.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 128;
constexpr uint32_t kHeight = 96;

// Every light's mask of `cptsv` equals `ptsv`'s, pixel for pixel.
void expectPtsvsMasks(const gpu::Rendering& ptsv, const gpu::Rendering& cptsv) {
  ASSERT_EQ(cptsv.masks.size(), ptsv.masks.size());
  for (size_t light = 0; light < ptsv.masks.size(); ++light)
    EXPECT_EQ(compareMasks(kWidth, kHeight, ptsv.masks[light], cptsv.masks[light]).differing, 0u) << light;
}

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
        expectPtsvsMasks(ptsv, cptsv);
      }
    gpu::MethodOptions small = options("cptsv", 16, "on");
    small.testHooks.cptsvPoolClusters = 64;
    for (const gpu::MethodOptions& o : {small, options("cptsv", 16, "off", 1)}) {
      const gpu::Rendering cptsv = renderer.render(scene, kWidth, kHeight, o, view);
      expectPtsvsMasks(ptsv, cptsv);
    }
  }
  test::expectNoValidationErrors(renderer);
}

// The Morton-keyed hierarchy's nodes group clusters of several tiles and depths, its level sizes
// follow the frame: the same mask as ptsv's at the default branching factor, at the smallest with
// queues of one pair (nearly all the work depth first) and at the largest (two member words).
TEST(GpuCptsv, MortonHierarchyMaskIsPtsvs) {
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const char* spec : {"cube-edge", "spheres:3x3:segments=16"}) {
    SCOPED_TRACE(spec);
    const Scene scene = loadScene(spec);
    const gpu::FrameView view{scene.camera, {scene.light, glm::vec4(0.4f, 1.0f, 0.3f, 0.0f)}};
    const gpu::Rendering ptsv = renderer.render(scene, kWidth, kHeight, options("ptsv", 32), view);
    ASSERT_EQ(ptsv.masks.size(), 2u);
    // (branching factor, queue pairs; 0: the default)
    for (const auto& [branching, queuePairs] : {std::pair{32u, 0u}, {8u, 1u}, {64u, 0u}}) {
      SCOPED_TRACE(testing::Message() << "B " << branching << ", queue pairs " << queuePairs);
      gpu::MethodOptions o = options("cptsv", branching, "auto", queuePairs);
      gpu::setOptionValue(o, gpu::MethodOption::CptsvHierarchy, "morton");
      const gpu::Rendering cptsv = renderer.render(scene, kWidth, kHeight, o, view);
      expectPtsvsMasks(ptsv, cptsv);
    }
  }
  test::expectNoValidationErrors(renderer);
}

// Light (0, 10, 0), occluder O at y = 2 with corners a = (0, 2, -1), (1, 2, 1), (-1, 2, 1) over a
// ground square: at y = 0 O's shadow is the triangle a' = (0, -1.25), (+-1.25, 1.25) in (x, z). A
// wall W at z = -1.3, 0.5 high, lies beyond a's ray from the light, outside O's frustum, yet a box
// of it that spans x = 0 has points inside each side plane through a: only the wedge along the ray
// culls it. W shadows the ground for z in (-1.369, -1.3).
Scene wedgeScene() {
  Scene scene;
  scene.name = "cptsv-wedge";
  scene.positions = {{0.0f, 2.0f, -1.0f},  {1.0f, 2.0f, 1.0f},   {-1.0f, 2.0f, 1.0f},
                     {-3.0f, 0.0f, -4.0f}, {3.0f, 0.0f, -4.0f},  {3.0f, 0.0f, 3.0f},  {-3.0f, 0.0f, 3.0f},
                     {-3.0f, 0.0f, -1.3f}, {3.0f, 0.0f, -1.3f},  {3.0f, 0.5f, -1.3f}, {-3.0f, 0.5f, -1.3f}};
  scene.triangles = {{0, 1, 2}, {3, 4, 5}, {3, 5, 6}, {7, 8, 9}, {7, 9, 10}};
  scene.meshes.push_back({"wedge", 0, 5, glm::vec3(0.8f)});
  scene.light = glm::vec4(0.0f, 10.0f, 0.0f, 1.0f);
  // Off x = 0, so that the cells' boxes do not split at the ray.
  scene.camera = test::lookingAt({0.1f, 6.0f, -8.0f}, {0.1f, 0.0f, -1.0f});
  return scene;
}

// The mask against the shadow known by hand (ground pixels more than 0.02 from O's shadow's edges,
// outside W's; O lit) and ptsv's bit for bit, with the wedges culling: a wedge test that culled a
// box with a shadowed sample (taken unconditionally, or a plane other than a sum of two) loses
// shadow.
TEST(GpuCptsv, WedgeTestCullsOnlyBoxesOutsideTheFrustum) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = wedgeScene();
  const gpu::FrameView view{scene.camera, {scene.light}};
  const gpu::Rendering ptsv = renderer.render(scene, kWidth, kHeight, options("ptsv", 32), view);
  const gpu::Rendering cptsv = renderer.render(scene, kWidth, kHeight, options("cptsv", 32), view);
  ASSERT_EQ(cptsv.masks.size(), 1u);
  EXPECT_EQ(compareMasks(kWidth, kHeight, ptsv.masks[0], cptsv.masks[0]).differing, 0u);
  // Signed distances in (x, z) from the shadow's edges a'b', b'c', c'a', positive inside.
  const auto inside = [](const glm::vec3& p) {
    const float s = 1.0f / std::sqrt(5.0f);
    return std::min({(p.z + 1.25f - 2.0f * p.x) * s, 1.25f - p.z, (p.z + 1.25f + 2.0f * p.x) * s});
  };
  uint32_t shadowed = 0, lit = 0, wall = 0;
  for (size_t i = 0; i < cptsv.gbuffer.triangle.size(); ++i) {
    const uint32_t t = cptsv.gbuffer.triangle[i];
    const glm::vec3 p = cptsv.gbuffer.position[i];
    wall += t == 3 || t == 4;
    if (t == GBuffer::kNoHit || t >= 3 || (p.z > -1.42f && p.z < -1.25f)) continue;
    const float d = t == 0 ? -1.0f : inside(p);
    if (std::abs(d) < 0.02f) continue;
    EXPECT_EQ(cptsv.masks[0][i], d > 0.0f ? 0 : 1) << "pixel " << i << " at " << p.x << ", " << p.y << ", " << p.z;
    (d > 0.0f ? shadowed : lit) += 1;
  }
  EXPECT_GT(shadowed, 100u);
  EXPECT_GT(lit, 100u);
  EXPECT_GT(wall, 100u);
  gpu::MethodOptions counting = options("cptsv", 32);
  counting.workCounters = true;
  const gpu::PathTimes times = renderer.renderPath(scene, kWidth, kHeight, counting, {view}, 1);
  ASSERT_EQ(times.frameCounts.size(), 1u);
  const std::map<std::string, double>& counts = times.frameCounts.front();
  EXPECT_GT(counts.count("cptsv_wedge_culls") ? counts.at("cptsv_wedge_culls") : 0.0, 0.0);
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
