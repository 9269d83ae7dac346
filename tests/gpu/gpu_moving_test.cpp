// Moving geometry (Session::updatePositions): every precise method, after each update of an
// animated scene, against the exact referee of the moved scene, as gpu_exactness_test compares
// (no mismatch away from a shadow boundary, fewer than 0.05% of the image next to one); the masks
// really move (each checked frame differs from time 0's); the methods that update in place do
// (no stage update_setup); and moving back to time 0 gives a mask identical to a fresh session's
// at time 0.
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/gpu/stages.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/animation.hpp"
#include "sombra/scene/load.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 96, kHeight = 72;
const double kTimes[] = {0.6, 1.7, 3.1};

uint64_t differing(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  return compareMasks(kWidth, kHeight, a, b).differing;
}

// The methods set up again on a move (stage update_setup); the others update in place
// (MethodTraits::positionUpdate), the welding of these scenes keeping the adjacency's counts.
bool setUpAgain(const std::string& method) {
  for (const char* again : {"cpusv", "sm", "cube", "dpsm", "mtsv"})
    if (method == again) return true;
  return false;
}

class GpuMoving : public ::testing::TestWithParam<std::string> {};

TEST_P(GpuMoving, ExactOnEveryFrameAndBackAtZero) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const std::string method = GetParam().substr(0, GetParam().find('+'));
  const gpu::MethodOptions options = test::singleFrame(method, GetParam() != method);
  for (const char* spec : {"spheres:3x2:segments=12:orbit", "hairball:6:wave"}) {
    SCOPED_TRACE(spec);
    const Scene scene = loadScene(spec);
    const auto animation = SceneAnimation::of(scene);
    ASSERT_TRUE(animation.has_value());
    const gpu::FrameView view{scene.camera, {scene.light}};
    gpu::Session session = renderer.open(scene, kWidth, kHeight, options);
    const gpu::Rendering still = session.render(view);
    EXPECT_EQ(still.stageMs.count(gpu::stage::kUpdate), 0u);
    // Before any move hssv's light is in its octree's hierarchy: the path the move gives up.
    if (method == "hssv") EXPECT_EQ(still.stageMs.count(gpu::stage::kEdgeRanges), 1u);

    Scene moved = scene;
    for (const double t : kTimes) {
      SCOPED_TRACE(t);
      moved.positions = animation->positionsAt(t);
      EXPECT_GE(session.updatePositions(moved.positions), 0.0);
      const gpu::Rendering r = session.render(view);
      EXPECT_EQ(r.stageMs.count(gpu::stage::kUpdate), 1u);
      EXPECT_EQ(r.stageMs.count(gpu::stage::kUpdateSetUp), setUpAgain(method) ? 1u : 0u);
      if (method == "hssv") {  // brute force once moved, its octree neither built again nor traversed
        EXPECT_EQ(r.stageMs.count(gpu::stage::kOctreeBuild), 0u);
        EXPECT_EQ(r.stageMs.count(gpu::stage::kEdgeRanges), 0u);
      }
      const ExactReferee referee(moved);
      const ReferenceComparison m = compareWithReference(referee, scene.camera, scene.light, r.gbuffer, r.masks.front());
      const uint64_t boundary = m.mask.differingNearBoundary + m.differingBoundaryInPixel - m.differingOffOwnTriangle;
      std::printf("%s %s t=%.1f: %llu compared, %llu differ, %llu next to a boundary, %llu elsewhere, %llu from t=0\n",
                  GetParam().c_str(), spec, t, (unsigned long long)m.comparedPixels,
                  (unsigned long long)m.mask.differing, (unsigned long long)boundary,
                  (unsigned long long)m.elsewhere.size(),
                  (unsigned long long)differing(r.masks.front(), still.masks.front()));
      EXPECT_GT(m.comparedPixels, 0u);
      EXPECT_TRUE(m.elsewhere.empty()) << "first at pixel " << (m.elsewhere.empty() ? 0 : m.elsewhere[0] % kWidth)
                                       << ", " << (m.elsewhere.empty() ? 0 : m.elsewhere[0] / kWidth);
      EXPECT_LT(double(boundary), 0.0005 * double(m.mask.pixels));
      EXPECT_GT(differing(r.masks.front(), still.masks.front()), 20u) << "the shadows did not move";
    }

    session.updatePositions(animation->positionsAt(0.0));
    const gpu::Rendering back = session.render(view);
    gpu::Session fresh = renderer.open(scene, kWidth, kHeight, options);
    const gpu::Rendering again = fresh.render(view);
    EXPECT_EQ(differing(back.masks.front(), again.masks.front()), 0u);
    EXPECT_EQ(differing(back.masks.front(), still.masks.front()), 0u);
  }
  test::expectNoValidationErrors(renderer);
}

INSTANTIATE_TEST_SUITE_P(Methods, GpuMoving, ::testing::ValuesIn(test::methodVariants()),
                         [](const auto& info) { return test::variantTestName(info.param); });

// --gbuffer-planes visibility computes its triangles' planes once per scene content: after a move
// its G-buffer has the bits of the vertex way's, which computes them every frame.
TEST(GpuMovingSessions, VisibilityPlanesFollowTheMove) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:2x2:segments=12:orbit");
  const auto animation = SceneAnimation::of(scene);
  ASSERT_TRUE(animation.has_value());
  const gpu::FrameView view{scene.camera, {scene.light}};
  gpu::MethodOptions options = test::singleFrame("cssv");
  options.frame.gbufferPlanes = gpu::FrameOptions::GBufferPlanes::Vertex;
  gpu::Session vertex = renderer.open(scene, kWidth, kHeight, options);
  options.frame.gbufferPlanes = gpu::FrameOptions::GBufferPlanes::Visibility;
  gpu::Session visibility = renderer.open(scene, kWidth, kHeight, options);
  const gpu::Rendering still = visibility.render(view);
  for (const double t : kTimes) {
    SCOPED_TRACE(t);
    vertex.updatePositions(animation->positionsAt(t));
    visibility.updatePositions(animation->positionsAt(t));
    const gpu::Rendering a = vertex.render(view);
    const gpu::Rendering b = visibility.render(view);
    EXPECT_NE(a.gbuffer.position, still.gbuffer.position);
    EXPECT_EQ(a.gbuffer.triangle, b.gbuffer.triangle);
    EXPECT_EQ(a.gbuffer.position, b.gbuffer.position);
    EXPECT_EQ(a.gbuffer.normal, b.gbuffer.normal);
    EXPECT_EQ(a.masks, b.masks);
  }
  test::expectNoValidationErrors(renderer);
}

// What the session refuses, and a session sharing its scene with another is not moved under it.
TEST(GpuMovingSessions, SharedScenesMoveApartAndBadPositionsThrow) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:2x2:segments=12:orbit");
  const gpu::MethodOptions options = test::singleFrame("cssv");
  const gpu::FrameView view{scene.camera, {scene.light}};
  gpu::Session moving = renderer.open(scene, kWidth, kHeight, options);
  gpu::Session still = renderer.open(scene, kWidth, kHeight, options);
  const gpu::Rendering before = still.render(view);
  moving.updatePositions(SceneAnimation::of(scene)->positionsAt(1.0));
  EXPECT_GT(differing(moving.render(view).masks.front(), before.masks.front()), 20u);
  EXPECT_EQ(differing(still.render(view).masks.front(), before.masks.front()), 0u);
  EXPECT_EQ(differing(renderer.render(scene, kWidth, kHeight, options, view).masks.front(), before.masks.front()), 0u);

  std::vector<glm::vec3> positions = scene.positions;
  positions.pop_back();
  EXPECT_THROW(moving.updatePositions(positions), std::invalid_argument);
  positions = scene.positions;
  positions[3].y = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(moving.updatePositions(positions), std::invalid_argument);
  test::expectNoValidationErrors(renderer);
}

}  // namespace
}  // namespace sombra
