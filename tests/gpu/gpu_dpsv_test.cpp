// dpsv's own contracts besides exactness (the exactness suites cover that): the TOP tree is built
// in one order, so a view gives the same mask every frame and in every renderer, and the same tree
// however its rounds are split between dispatches; the mask of a sample depends on the sample
// alone, not on the camera; the three traversals give the same mask;
// leaving out what the closed parts do not need keeps the mask; the memory estimate is what the
// method allocates, and a budget below it is refused.
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "closed_part_views.hpp"
#include "gpu_test_renderer.hpp"
#include "reference/hand_scenes.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 128;
constexpr uint32_t kHeight = 96;

gpu::MethodOptions dpsv(const std::string& traversal = "stack", bool coherent = true) {
  gpu::MethodOptions options = test::singleFrame("dpsv");
  gpu::setOptionValue(options, gpu::MethodOption::DpsvTraversal, traversal);
  options.dpsv.coherent = coherent;
  return options;
}

uint64_t shadowedSamples(const gpu::Rendering& r, size_t light) {
  uint64_t n = 0;
  for (size_t i = 0; i < r.masks[light].size(); ++i) n += r.gbuffer.triangle[i] != GBuffer::kNoHit && !r.masks[light][i];
  return n;
}

void expectSameMasks(const gpu::Rendering& a, const gpu::Rendering& b) {
  ASSERT_EQ(a.masks.size(), b.masks.size());
  for (size_t light = 0; light < a.masks.size(); ++light) {
    EXPECT_GT(shadowedSamples(a, light), 0u) << "light " << light;
    EXPECT_EQ(compareMasks(a.gbuffer.width, a.gbuffer.height, a.masks[light], b.masks[light]).differing, 0u)
        << "light " << light;
  }
}

// A point and a directional light.
gpu::FrameView twoLights(const Scene& scene) {
  return gpu::FrameView{scene.camera, {scene.light, glm::vec4(0.4f, 1.0f, 0.3f, 0.0f)}};
}

// The "blinking" of the thesis' DPSV (Sec. 8.3): ten frames of one view, and the same view in a
// renderer of its own, give one mask bit for bit.
TEST(GpuDpsv, SameMaskEveryFrameAndInEveryRenderer) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  const gpu::FrameView view = twoLights(scene);
  gpu::Session session = renderer.open(scene, kWidth, kHeight, dpsv());
  const gpu::Rendering first = session.render(view);
  for (int frame = 1; frame < 10; ++frame) {
    SCOPED_TRACE(testing::Message() << "frame " << frame);
    expectSameMasks(first, session.render(view));
  }
  gpu::Renderer other(gpu::DeviceOptions{"", false, {}});
  expectSameMasks(first, other.render(scene, kWidth, kHeight, dpsv(), view));
  test::expectNoValidationErrors(renderer);
}

// The samples of one camera, shadowed with the frame's camera elsewhere: the same mask, so which
// triangles shadow a world point never depends on where the camera is. The pixels left in doubt
// are re-decided for the moved camera's rays (renderer.hpp), other points: with every triangle
// those happen to agree here; the closed parts leave a few more in doubt (14 and 22 of the two
// lights' instead of 9 and 16), and one of them does not.
TEST(GpuDpsv, MaskOfASampleDoesNotDependOnTheCamera) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  const gpu::FrameView view = twoLights(scene);
  gpu::MethodOptions options = dpsv();
  options.dpsv.closedParts = false;
  const gpu::Rendering seen = renderer.render(scene, kWidth, kHeight, options, view);
  gpu::Session session = renderer.open(scene, kWidth, kHeight, options);
  for (const glm::vec3 move : {glm::vec3(4.0f, 1.0f, -3.0f), glm::vec3(-6.0f, 5.0f, 2.0f)}) {
    gpu::FrameView moved = view;
    moved.camera.position += move;
    expectSameMasks(seen, session.render(moved, seen.gbuffer));
  }
  test::expectNoValidationErrors(renderer);
}

// Stack, stackless and hybrid visit the same nodes, each sample alone or its subgroup's samples
// together: one mask, on the tie-heavy cube-edge too.
TEST(GpuDpsv, TraversalsGiveTheSameMask) {
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const char* spec : {"cube-edge", "spheres:3x3:segments=16"}) {
    SCOPED_TRACE(spec);
    const Scene scene = loadScene(spec);
    const gpu::FrameView view = twoLights(scene);
    const gpu::Rendering stack = renderer.render(scene, kWidth, kHeight, dpsv("stack", false), view);
    for (const char* traversal : {"stack", "hybrid", "stackless"})
      for (const bool coherent : {false, true}) {
        if (traversal == std::string("stack") && !coherent) continue;
        SCOPED_TRACE(testing::Message() << traversal << (coherent ? " coherent" : " alone"));
        expectSameMasks(stack, renderer.render(scene, kWidth, kHeight, dpsv(traversal, coherent), view));
      }
  }
  test::expectNoValidationErrors(renderer);
}

// The mask at width x height and the dpsv counts at kWidth x kHeight of a small spheres scene with
// the environment's `variable` set to `value`, then without it: the same mask and the same counts.
void expectSameTreeWithAndWithout(const char* variable, const char* value, uint32_t width, uint32_t height) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  const gpu::FrameView view{scene.camera, {scene.light}};
  gpu::MethodOptions counting = dpsv("stack", false);
  counting.workCounters = true;
  const auto frame = [&] {
    return std::make_pair(renderer.render(scene, width, height, dpsv("stack", false), view),
                          renderer.renderPath(scene, kWidth, kHeight, counting, {view}, 1).frameCounts.at(0));
  };
  setenv(variable, value, 1);
  const auto [with, withCounts] = frame();
  unsetenv(variable);
  const auto [without, withoutCounts] = frame();
  expectSameMasks(without, with);
  for (const char* count : {"dpsv_samples", "dpsv_nodes"}) {
    EXPECT_GT(withoutCounts.count(count) ? withoutCounts.at(count) : 0.0, 0.0) << count;
    EXPECT_EQ(withCounts.count(count) ? withCounts.at(count) : -1.0, withoutCounts.at(count)) << count;
  }
  test::expectNoValidationErrors(renderer);
}

// The most work groups of an indirect dispatch forced to 1 (SOMBRA_DPSV_MAX_GROUPS,
// dpsv_method.cpp): the build's listed rounds and the careful pass stride over lists longer than
// one work group (at twice the size some hundred samples go to the careful pass). The same mask,
// and the same counts: the same tree (a round that left triangles to the last dispatch could build
// another, with the same mask). The limited frames first, so that no
// pixel they would leave unwritten could hold the other's verdict in reused memory.
TEST(GpuDpsv, ListsLongerThanTheirDispatchGiveTheSameMaskAndTree) {
  expectSameTreeWithAndWithout("SOMBRA_DPSV_MAX_GROUPS", "1", 2 * kWidth, 2 * kHeight);
}

// The listed rounds forced to 1 (SOMBRA_DPSV_LISTED_ROUNDS, dpsv_method.cpp): round 0's dispatch
// lists the triangles pending in round 1 for the last dispatch, which takes every round after it
// over its lists, as it takes those after the 32 listed on the Conference room. The same mask and
// the same counts as with every round listed: the same tree (had round 0 not listed them, round
// 1 would find none pending and most triangles would be left out of the tree).
TEST(GpuDpsv, TheLastDispatchGoesOnFromTheListedRoundsLists) {
  expectSameTreeWithAndWithout("SOMBRA_DPSV_LISTED_ROUNDS", "1", kWidth, kHeight);
}

// The build's first phase forced to 1 key (SOMBRA_DPSV_PHASE_KEYS, dpsv_method.cpp): the phases
// ending at keys 1, 4, 16, ..., 1,024 list their triangles in rounds 0, 6, ..., 30 and the rest in
// the last dispatch's first round (32), where the scene's 2,018 triangles otherwise all start in
// round 0. The same mask and the same counts: the same tree (with the last phase never listed, 1,140
// pixels differ; with every phase listing the keys before it again, the build never ends).
TEST(GpuDpsv, TrianglesListedInPhasesBuildTheSameTree) {
  expectSameTreeWithAndWithout("SOMBRA_DPSV_PHASE_KEYS", "1", kWidth, kHeight);
}

// A sliver whose samples' error is unknown (its angle of 1e-5 at its first corner: the G-buffer's
// bound fails, gbuffer_sample.glslh), a quad in its plane beside it and, in the second scene, a
// triangle above it. With only its plane's triangles no sample is in doubt; with the triangle above
// every sample of the sliver is (dpsv_traverse.comp.glsl's unknownSampleInDoubt() decides these
// without a traversal where the root's triangle is off the sliver's plane).
TEST(GpuDpsv, SamplesOfUnknownErrorAreInDoubtOnlyBesideATriangleOffTheirPlane) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const float far = 2.0e5f;
  for (const bool above : {false, true}) {
    SCOPED_TRACE(above ? "a triangle above" : "the plane's triangles alone");
    // The first triangle is the tree's root (the insertion order's key 0): the one above where
    // there is one, else the quad's, the sliver last.
    Scene scene;
    if (above) {
      scene.positions = {{far - 2, 0.5f, -0.3f}, {far - 2, 0.5f, 0.3f}, {far - 1.5f, 0.5f, 0}};
      scene.triangles = {{0, 1, 2}};
      scene.meshes.push_back({"above", 0, 1, glm::vec3(0.8f)});
    }
    test::addQuad(scene, "beside", {far - 3, 0, 1.5f}, {far - 3, 0, 3}, {far, 0, 3}, {far, 0, 1.5f});
    const auto base = uint32_t(scene.positions.size()), sliverIndex = uint32_t(scene.triangles.size());
    scene.positions.insert(scene.positions.end(), {{0, 0, 0}, {far, 0, -1}, {far, 0, 1}});
    scene.triangles.push_back({base, base + 1, base + 2});
    scene.meshes.push_back({"sliver", sliverIndex, 1, glm::vec3(0.8f)});
    scene.light = {far - 1, 10, 0, 1};
    scene.camera = test::lookingAt({far - 3, 2, 0}, {far - 1, 0, 0.5f});
    const gpu::FrameView view{scene.camera, {scene.light}};
    // The two passes, and the subgroups' traversal.
    for (const auto& [traversal, coherent] : {std::pair{"stack", false}, std::pair{"hybrid", true}}) {
      SCOPED_TRACE(testing::Message() << traversal << (coherent ? " coherent" : " alone"));
      const gpu::Rendering r = renderer.render(scene, kWidth, kHeight, dpsv(traversal, coherent), view);
      uint64_t sliver = 0;
      for (const uint32_t t : r.gbuffer.triangle) sliver += t == sliverIndex;
      ASSERT_GT(sliver, 100u);
      EXPECT_EQ(r.redecidedPixels.at(0), above ? sliver : 0u);
    }
  }
  test::expectNoValidationErrors(renderer);
}

// Closed parts (--dpsv-closed-parts, sombra/topology/closed_parts.hpp): the spheres keep only their
// triangles facing a point light above them or a direction, and only those facing away from a
// light inside one. The mask is the one of every triangle, and the traversal visits fewer nodes.
TEST(GpuDpsv, ClosedPartsKeepTheMaskWithFewerNodes) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  gpu::FrameView view = twoLights(scene);
  view.lights.push_back(test::lightInsideFirstMesh(scene));
  gpu::MethodOptions off = dpsv("stack", false);
  off.dpsv.closedParts = false;
  const gpu::MethodOptions on = dpsv("stack", false);
  ASSERT_TRUE(on.dpsv.closedParts);
  expectSameMasks(renderer.render(scene, kWidth, kHeight, off, view), renderer.render(scene, kWidth, kHeight, on, view));
  const auto nodes = [&](const gpu::MethodOptions& options) {
    return test::frameWorkCounts(renderer, scene, kWidth, kHeight, options, view).at("dpsv_nodes");
  };
  EXPECT_LT(nodes(on), nodes(off));
  test::expectNoValidationErrors(renderer);
}

TEST(GpuDpsv, MemoryEstimateIsWhatItAllocatesAndABudgetBelowIsRefused) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  // The estimate is the default traversal's (the two passes), the others' at most it: they leave
  // out the list of samples for the careful pass.
  const gpu::WorkloadSize size{scene.triangles.size(), scene.positions.size(), kWidth, kHeight};
  const uint64_t estimate = gpu::findMethod("dpsv").memoryEstimate(size);
  EXPECT_EQ(renderer.render(scene, kWidth, kHeight, dpsv("stack", false)).memoryBytes.at("dpsv"), estimate);
  EXPECT_LT(renderer.render(scene, kWidth, kHeight, dpsv()).memoryBytes.at("dpsv"), estimate);
  // spheres:6x6 holds more than 1 MiB of tree.
  gpu::MethodOptions budget = dpsv();
  budget.memoryBudgetMiB = 1;
  try {
    renderer.render(loadScene("spheres:6x6"), 32, 32, budget);
    ADD_FAILURE() << "dpsv rendered over its budget";
  } catch (const gpu::OptionError& e) {
    EXPECT_EQ(e.option(), gpu::MethodOption::MemoryBudget) << e.what();
    EXPECT_NE(e.problem().find("TOP tree"), std::string::npos) << e.what();
  }
  EXPECT_THROW(dpsv("recursive"), gpu::OptionError);
  test::expectNoValidationErrors(renderer);
}

}  // namespace
}  // namespace sombra
