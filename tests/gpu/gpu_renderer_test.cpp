// The renderer's contracts besides exactness: device and method errors, frame rings, rebuilds.
#include <string>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 96;
constexpr uint32_t kHeight = 64;

gpu::MethodOptions singleFrame(const std::string& method) {
  gpu::MethodOptions options;
  options.method = method;
  options.warmupFrames = 0;
  options.measuredFrames = 1;
  return options;
}

TEST(GpuRenderer, UnknownDeviceNameIsAnInputErrorListingTheDevices) {
  try {
    gpu::Renderer renderer(gpu::DeviceOptions{"no-such-device-xyz", false, {}});
    FAIL() << "a renderer was created on " << renderer.deviceName();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "--device");
    EXPECT_NE(std::string(e.what()).find("no-such-device-xyz"), std::string::npos) << e.what();
  }
}

TEST(GpuRenderer, UnknownMethodIsAnInputError) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("cube-edge");
  EXPECT_THROW(renderer.render(scene, kWidth, kHeight, singleFrame("no-such-method")), InputError);
  test::expectNoValidationErrors(renderer);
}

TEST(GpuRenderer, EveryMethodGivesTheSameMaskOverAFrameRingAsInOneFrame) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("default");
  for (const std::string& method : gpu::methodNames()) {
    SCOPED_TRACE(method);
    const gpu::Rendering one = renderer.render(scene, kWidth, kHeight, singleFrame(method));
    gpu::MethodOptions ring = singleFrame(method);
    ring.warmupFrames = 2;
    ring.measuredFrames = 5;  // more frames than slots: every slot is reused
    const gpu::Rendering many = renderer.render(scene, kWidth, kHeight, ring);
    EXPECT_EQ(maskChecksum(one.mask), maskChecksum(many.mask));
    EXPECT_EQ(one.gbuffer.triangle, many.gbuffer.triangle);
    EXPECT_EQ(many.stageMs.count("gbuffer"), 1u);
    EXPECT_EQ(many.stageMs.count("total"), 1u);
    EXPECT_GT(many.memoryBytes.at("gbuffer"), 0u);
    EXPECT_GT(many.memoryBytes.at(method), 0u);
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuRenderer, RtRebuildEveryFrameGivesTheSameMaskAndTimesTheBuild) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  const gpu::Rendering once = renderer.render(scene, kWidth, kHeight, singleFrame("rt"));
  gpu::MethodOptions rebuild = singleFrame("rt");
  rebuild.rebuildEveryFrame = true;
  rebuild.measuredFrames = 3;
  const gpu::Rendering every = renderer.render(scene, kWidth, kHeight, rebuild);
  EXPECT_EQ(maskChecksum(once.mask), maskChecksum(every.mask));
  EXPECT_EQ(once.stageMs.count("as_build"), 0u);
  EXPECT_EQ(every.stageMs.count("as_build"), 1u);
  test::expectNoValidationErrors(renderer);
}

TEST(GpuRenderer, CssvAndCpusvCountTheSameVolumes) {
  // Both draw the reference-edge silhouette's sides and caps, only in another order, so the
  // stencil counts and masks agree exactly.
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const char* spec : {"default", "cube-edge", "spheres:3x3:segments=16"}) {
    SCOPED_TRACE(spec);
    const Scene scene = loadScene(spec);
    const gpu::Rendering cssv = renderer.render(scene, kWidth, kHeight, singleFrame("cssv"));
    const gpu::Rendering cpusv = renderer.render(scene, kWidth, kHeight, singleFrame("cpusv"));
    const MaskComparison m = compareMasks(kWidth, kHeight, cpusv.mask, cssv.mask);
    EXPECT_EQ(m.differing, 0u);
    for (const char* stage : {"silhouette", "cap_geometry", "sides", "caps", "mask"})
      EXPECT_EQ(cssv.stageMs.count(stage), 1u) << stage;
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuRenderer, CpusvReportsItsCpuStages) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const gpu::Rendering r = renderer.render(loadScene("cube-edge"), kWidth, kHeight, singleFrame("cpusv"));
  for (const char* stage : {"silhouette_cpu", "volume_cpu", "upload_cpu", "sides", "caps", "mask"})
    EXPECT_EQ(r.stageMs.count(stage), 1u) << stage;
  test::expectNoValidationErrors(renderer);
}

}  // namespace
}  // namespace sombra
