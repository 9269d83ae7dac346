// What changes per frame reaches the methods per frame: several lights in one frame each get their
// own mask, equal to rendering with that light alone; timers change no result; method traits
// decide which options a method takes and what it needs.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/gpu/input_names.hpp"
#include "sombra/gpu/stages.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 80;
constexpr uint32_t kHeight = 60;

// The scene's light; a point light inside the scene's box (hssv's octree path) above the spheres;
// a directional light (hssv's fallback; side quads of three vertices).
std::vector<glm::vec4> threeLights(const Scene& scene) {
  const Bounds b = scene.bounds();
  const glm::vec3 inside = b.min + glm::vec3(0.3f, 0.9f, 0.6f) * b.extent();
  return {scene.light, glm::vec4(inside, 1.0f), glm::vec4(0.3f, 1.0f, 0.2f, 0.0f)};
}

std::vector<std::string> deviceMethods() {
  std::vector<std::string> names;
  for (const gpu::MethodTraits& t : gpu::methodTraits())
    if (t.onDevice) names.push_back(t.name);
  return names;
}

TEST(GpuFrameInputs, EveryLightOfAFrameGetsTheMaskOfThatLightAlone) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("default");
  const std::vector<glm::vec4> lights = threeLights(scene);
  for (const std::string& method : deviceMethods()) {
    for (const bool zPass : {false, true}) {
      if (zPass && !gpu::findMethod(method).stencil()) continue;
      SCOPED_TRACE(method + (zPass ? " z-pass" : ""));
      const gpu::MethodOptions options = test::singleFrame(method, zPass);
      const gpu::Rendering all = renderer.render(scene, kWidth, kHeight, options, gpu::FrameView{scene.camera, lights});
      ASSERT_EQ(all.masks.size(), lights.size());
      for (size_t i = 0; i < lights.size(); ++i) {
        const gpu::Rendering alone =
            renderer.render(scene, kWidth, kHeight, options, gpu::FrameView{scene.camera, {lights[i]}});
        uint64_t shadowed = 0;
        for (const uint8_t m : alone.masks.front()) shadowed += m == 0;
        EXPECT_GT(shadowed, 0u) << "light " << i;
        EXPECT_EQ(compareMasks(kWidth, kHeight, all.masks[i], alone.masks.front()).differing, 0u) << "light " << i;
      }
      // The lights differ, so do their masks: each pass wrote its own layer.
      EXPECT_GT(compareMasks(kWidth, kHeight, all.masks[0], all.masks[2]).differing, 0u);
    }
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuFrameInputs, TimingChangesNoMaskAndRecordsItsOwnQuantities) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("default");
  for (const std::string& method : deviceMethods()) {
    SCOPED_TRACE(method);
    gpu::MethodOptions stages = test::singleFrame(method);
    stages.measuredFrames = 2;
    const gpu::Rendering a = renderer.render(scene, kWidth, kHeight, stages);
    EXPECT_GT(a.stageMs.count(gpu::stage::kTotal), 0u);
    EXPECT_GT(a.stageMs.count(gpu::stage::kShadow), 0u);
    EXPECT_EQ(a.stageMs.count(gpu::stage::kTotalFrame), 0u);
    for (const gpu::Timing timing : {gpu::Timing::Off, gpu::Timing::Frame, gpu::Timing::Both}) {
      SCOPED_TRACE(gpu::toString(timing));
      gpu::MethodOptions options = stages;
      options.timing = timing;
      const gpu::Rendering b = renderer.render(scene, kWidth, kHeight, options);
      EXPECT_EQ(compareMasks(kWidth, kHeight, a.masks.front(), b.masks.front()).differing, 0u);
      EXPECT_EQ(a.shaded.pixels, b.shaded.pixels);
      const bool perStage = timing == gpu::Timing::Both, wholeFrame = timing != gpu::Timing::Off;
      EXPECT_EQ(b.stageMs.count(gpu::stage::kTotal), perStage ? 1u : 0u);
      EXPECT_EQ(b.stageMs.count(gpu::stage::kGBuffer), perStage ? 1u : 0u);
      EXPECT_EQ(b.stageMs.count(gpu::stage::kTotalFrame), wholeFrame ? 1u : 0u);
      if (wholeFrame) {
        EXPECT_GT(b.stageMs.at(gpu::stage::kTotalFrame), 0.0);
      }
      for (const auto& [stage, ms] : b.stageMs) {
        if (!perStage && stage != gpu::stage::kTotalFrame) {
          EXPECT_NE(stage.find("_cpu"), std::string::npos) << stage;
        }
      }
    }
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuFrameInputs, AnOptionTheMethodDoesNotTakeIsAnErrorNamingIt) {
  using O = gpu::MethodOption;
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("cube-edge");
  gpu::MethodOptions algorithm = test::singleFrame("rt");
  algorithm.cpusv.algorithm = MultiplicityAlgorithm::Naive;
  gpu::MethodOptions rebuild = test::singleFrame("cssv");
  rebuild.rt.rebuild = gpu::RtOptions::Rebuild::EveryFrame;
  // A value of an option the method takes is checked against the table as the CLI's spelling is.
  gpu::MethodOptions counter = test::singleFrame("cssv");
  counter.stencil.volumeCounter = gpu::StencilOptions::VolumeCounter(7);
  gpu::MethodOptions culling = test::singleFrame("cube");
  culling.shadowMap.cubeCulling = gpu::ShadowMapOptions::Culling(7);
  gpu::MethodOptions branching = test::singleFrame("ptsv");
  branching.viewSamples.branching = 12;
  for (const auto& [options, option] : {std::pair{algorithm, O::Algorithm}, std::pair{rebuild, O::RtRebuild},
                                        std::pair{counter, O::VolumeCounter}, std::pair{culling, O::CubeCulling},
                                        std::pair{branching, O::PtsvBranching}}) {
    try {
      renderer.render(scene, kWidth, kHeight, options);
      ADD_FAILURE() << gpu::methodName(options.method) << " rendered";
    } catch (const gpu::OptionError& e) {
      EXPECT_EQ(e.option(), option) << e.what();
    }
  }
  try {
    renderer.render(scene, kWidth, kHeight, test::singleFrame("rt-cpu"));
    ADD_FAILURE() << "rt-cpu rendered on the device";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), gpu::input::kMethod) << e.what();
  }
  // The options a method takes are accepted.
  gpu::MethodOptions cpusv = test::singleFrame("cpusv");
  cpusv.cpusv.algorithm = MultiplicityAlgorithm::Robust3;
  cpusv.cpusv.kernel = SilhouetteKernel::Scalar;
  EXPECT_EQ(renderer.render(scene, kWidth, kHeight, cpusv).masks.size(), 1u);
}

TEST(GpuFrameInputs, LightsThatAreNeitherPointsNorDirectionsAreInputErrors) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("cube-edge");
  for (const glm::vec4& light : {glm::vec4(0.0f, 5.0f, 0.0f, -1.0f), glm::vec4(0.0f), glm::vec4(NAN, 1.0f, 0.0f, 1.0f)}) {
    try {
      renderer.render(scene, kWidth, kHeight, test::singleFrame("cssv"), gpu::FrameView{scene.camera, {light}});
      ADD_FAILURE() << "rendered with light w = " << light.w;
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), gpu::input::kLight);
    }
  }
  EXPECT_THROW(renderer.render(scene, kWidth, kHeight, test::singleFrame("cssv"), gpu::FrameView{scene.camera, {}}),
               InputError);
}

TEST(GpuFrameInputs, TraitsNameEveryFeatureTheDeviceMustHave) {
  gpu::Renderer& renderer = test::validatedRenderer();
  // lavapipe has every feature the methods use.
  for (const gpu::MethodTraits& t : gpu::methodTraits()) EXPECT_TRUE(renderer.missingFeatures(t).empty()) << t.name;
  gpu::Renderer limited(gpu::DeviceOptions{"", false, {"tessellationShader", "rayQuery"}});
  const auto missing = limited.missingFeatures(gpu::findMethod("tssv"));
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing.front(), gpu::DeviceFeature::TessellationShader);
  // Without ray queries the renderer enables no acceleration structures either.
  const auto rt = limited.missingFeatures(gpu::findMethod("rt"));
  EXPECT_NE(std::find(rt.begin(), rt.end(), gpu::DeviceFeature::RayQuery), rt.end());
  EXPECT_TRUE(limited.missingFeatures(gpu::findMethod("cssv")).empty());
  EXPECT_TRUE(limited.missingFeatures(gpu::findMethod("rt-cpu")).empty());
  for (const std::string& name : gpu::deviceFeatureNames())
    EXPECT_EQ(gpu::featureName(*gpu::parseDeviceFeature(name)), name);
}

TEST(GpuFrameInputs, MemoryEstimatesAreWithinAFactorOfFourOfWhatIsAllocated) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  const gpu::WorkloadSize size{scene.triangles.size(), scene.positions.size(), kWidth, kHeight};
  // A light inside the scene's box: hssv's octree is in use.
  const gpu::FrameView view{scene.camera, {threeLights(scene)[1]}};
  for (const std::string& method : deviceMethods()) {
    SCOPED_TRACE(method);
    const gpu::Rendering r = renderer.render(scene, kWidth, kHeight, test::singleFrame(method), view);
    const double actual = double(r.memoryBytes.at(method));
    const double estimate = double(gpu::findMethod(method).memoryEstimate(size));
    EXPECT_GE(estimate, actual / 4.0) << "estimate " << estimate << ", allocated " << actual;
    EXPECT_LE(estimate, actual * 4.0) << "estimate " << estimate << ", allocated " << actual;
  }
}

}  // namespace
}  // namespace sombra
