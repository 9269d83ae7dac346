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
#include "reference/hand_scenes.hpp"
#include "sombra/gpu/stages.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/animation.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/scene/procedural.hpp"
#include "support/degenerate_cases.hpp"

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
    // Before any move hssv's light takes its octree's hierarchy or its edge clusters (auto): the
    // path the move gives up.
    if (method == "hssv") {
      EXPECT_EQ(still.stageMs.count(gpu::stage::kEdgeRanges) + still.stageMs.count(gpu::stage::kClusterList), 1u);
    }

    Scene moved = scene;
    for (const double t : kTimes) {
      SCOPED_TRACE(t);
      moved.positions = animation->positionsAt(t);
      EXPECT_GE(session.updatePositions(moved.positions), 0.0);
      const gpu::Rendering r = session.render(view);
      EXPECT_EQ(r.stageMs.count(gpu::stage::kUpdate), 1u);
      EXPECT_EQ(r.stageMs.count(gpu::stage::kUpdateSetUp), setUpAgain(method) ? 1u : 0u);
      if (method == "hssv") {  // brute force once moved, its hierarchies neither built again nor used
        EXPECT_EQ(r.stageMs.count(gpu::stage::kOctreeBuild), 0u);
        EXPECT_EQ(r.stageMs.count(gpu::stage::kEdgeRanges), 0u);
        EXPECT_EQ(r.stageMs.count(gpu::stage::kEdgeClustersBuild), 0u);
        EXPECT_EQ(r.stageMs.count(gpu::stage::kClusterList), 0u);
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

// Moves in near-degenerate configurations (issue 26), at 64x48: the box of `box` moved by an offset
// of few bits towards the light, out of its old place, seen and lit after the move as
// gpu_grazing_light_test's box top: a point light 1e-6 of the diagonal above the moved top, 30
// units along it, so that the sides of the top's edges run within rounding of its samples; and the
// same move with scene, camera and light first translated by about 10^6 along x and z (not a power
// of two; every coordinate on float's 1/16 grid there, so that the translation and the move are
// exact; y by 3.5 only, where 1e-6 of the diagonal is 18 ulps). Every precise method, after the
// move, against the exact referee of the moved scene; and the move changes the mask, so that a
// method left with the old geometry fails (the stencil methods with the adjacency not rebuilt
// fail the referee, rt with its BLAS not refitted the change).
struct MovedView {
  Scene scene;                       // before the move
  std::vector<glm::vec3> moved;      // its positions after it
  Camera camera;                     // sees the moved top
  glm::vec4 light;                   // grazes the moved top
};

constexpr uint32_t kDegenerateWidth = 64, kDegenerateHeight = 48;
// The box's move: its top goes from y = 2 to 2.75.
const glm::vec3 kBoxMove(-2.25f, 0.75f, 0.75f);

// `box` with every coordinate on the 1/16 grid, translated by `offset` (exactly, or it throws).
MovedView movedBox(const glm::vec3& offset) {
  Scene base = makeProceduralScene("box");
  for (glm::vec3& p : base.positions) p = glm::round(p * 16.0f) / 16.0f;
  std::vector<glm::vec4> lights;  // the view's light is placed below
  MovedView v{test::translated(base, offset, lights), {}, {}, {}};
  v.moved = v.scene.positions;
  const MeshRange& box = v.scene.meshes.at(0);
  EXPECT_EQ(box.name, "box");
  std::vector<bool> onBox(v.moved.size(), false);
  for (uint32_t t = box.firstTriangle; t < box.firstTriangle + box.triangleCount; ++t)
    for (int k = 0; k < 3; ++k) onBox[v.scene.triangles[t][k]] = true;
  for (size_t i = 0; i < v.moved.size(); ++i)
    if (onBox[i]) {
      v.moved[i] += kBoxMove;
      EXPECT_EQ(v.moved[i] - kBoxMove, v.scene.positions[i]) << "the move is not exact";
    }
  const glm::vec3 top = offset + glm::vec3(0.0f, 2.0f, 0.0f) + kBoxMove;
  Scene after = v.scene;
  after.positions = v.moved;
  const float diagonal = after.bounds().diagonal();
  v.light = glm::vec4(top + 30.0f * glm::normalize(glm::vec3(-1.0f, 0.0f, 0.25f)) +
                          glm::vec3(0.0f, float(1e-6 * double(diagonal)), 0.0f),
                      1.0f);
  v.camera = test::lookingAt(top + glm::vec3(1.5f, 2.5f, 2.0f), top);
  return v;
}

class GpuMovingDegenerate : public ::testing::TestWithParam<std::string> {};

TEST_P(GpuMovingDegenerate, ExactAfterTheMove) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const std::string method = GetParam().substr(0, GetParam().find('+'));
  const gpu::MethodOptions options = test::singleFrame(method, GetParam() != method);
  for (const glm::vec3& offset : {glm::vec3(0.0f), glm::vec3(1000003.25f, 3.5f, -999980.5f)}) {
    const MovedView v = movedBox(offset);
    SCOPED_TRACE(offset.x == 0.0f ? "at the origin" : "about 10^6 from the origin");
    const gpu::FrameView view{v.camera, {v.light}};
    gpu::Session session = renderer.open(v.scene, kDegenerateWidth, kDegenerateHeight, options);
    const gpu::Rendering before = session.render(view);
    session.updatePositions(v.moved);
    const gpu::Rendering r = session.render(view);
    Scene moved = v.scene;
    moved.positions = v.moved;
    const ExactReferee referee(moved);
    const ReferenceComparison m = compareWithReference(referee, v.camera, v.light, r.gbuffer, r.masks.front());
    EXPECT_GT(m.comparedPixels, kDegenerateWidth * kDegenerateHeight / 4);
    EXPECT_TRUE(m.elsewhere.empty()) << m.elsewhere.size() << " pixels wrong, the first "
                                     << (m.elsewhere.empty() ? 0 : m.elsewhere[0] % kDegenerateWidth) << ", "
                                     << (m.elsewhere.empty() ? 0 : m.elsewhere[0] / kDegenerateWidth);
    EXPECT_GT(compareMasks(kDegenerateWidth, kDegenerateHeight, r.masks.front(), before.masks.front()).differing, 20u)
        << "the shadows did not move";
  }
  test::expectNoValidationErrors(renderer);
}

INSTANTIATE_TEST_SUITE_P(Methods, GpuMovingDegenerate, ::testing::ValuesIn(test::methodVariants()),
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
