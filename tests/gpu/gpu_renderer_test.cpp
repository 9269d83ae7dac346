// The renderer's contracts besides exactness: device and method errors, frame rings, rebuilds.
#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/gpu/input_names.hpp"
#include "sombra/gpu/stages.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/image/shading.hpp"
#include "sombra/reference/scene_shading.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 96;
constexpr uint32_t kHeight = 64;

TEST(GpuRenderer, UnknownDeviceNameIsAnInputErrorListingTheDevices) {
  try {
    gpu::Renderer renderer(gpu::DeviceOptions{"no-such-device-xyz", false, {}});
    FAIL() << "a renderer was created on " << renderer.deviceName();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), gpu::input::kDevice);
    EXPECT_NE(std::string(e.what()).find("no-such-device-xyz"), std::string::npos) << e.what();
  }
}

TEST(GpuRenderer, UnknownMethodIsAnInputError) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("cube-edge");
  EXPECT_THROW(renderer.render(scene, kWidth, kHeight, test::singleFrame("no-such-method")), InputError);
  test::expectNoValidationErrors(renderer);
}

TEST(GpuRenderer, EveryMethodGivesTheSameMaskOverAFrameRingAsInOneFrame) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("default");
  for (const gpu::MethodTraits& traits : gpu::methodTraits()) {
    if (!traits.onDevice) continue;
    const std::string& method = traits.name;
    SCOPED_TRACE(method);
    const gpu::Rendering one = renderer.render(scene, kWidth, kHeight, test::singleFrame(method));
    gpu::MethodOptions ring = test::singleFrame(method);
    ring.warmupFrames = 2;
    ring.measuredFrames = 5;  // more frames than slots: every slot is reused
    const gpu::Rendering many = renderer.render(scene, kWidth, kHeight, ring);
    EXPECT_EQ(maskChecksum(one.masks.front()), maskChecksum(many.masks.front()));
    EXPECT_EQ(one.gbuffer.triangle, many.gbuffer.triangle);
    EXPECT_EQ(many.stageMs.count(gpu::stage::kGBuffer), 1u);
    EXPECT_EQ(many.stageMs.count(gpu::stage::kTotal), 1u);
    EXPECT_GT(many.memoryBytes.at("gbuffer"), 0u);
    EXPECT_GT(many.memoryBytes.at(method), 0u);
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuRenderer, RtRebuildEveryFrameGivesTheSameMaskAndTimesTheBuild) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  const gpu::Rendering once = renderer.render(scene, kWidth, kHeight, test::singleFrame("rt"));
  gpu::MethodOptions rebuild = test::singleFrame("rt");
  rebuild.rt.rebuild = gpu::RtOptions::Rebuild::EveryFrame;
  rebuild.measuredFrames = 3;
  const gpu::Rendering every = renderer.render(scene, kWidth, kHeight, rebuild);
  EXPECT_EQ(maskChecksum(once.masks.front()), maskChecksum(every.masks.front()));
  EXPECT_EQ(once.stageMs.count(gpu::stage::kAccelerationBuild), 0u);
  EXPECT_EQ(every.stageMs.count(gpu::stage::kAccelerationBuild), 1u);
  test::expectNoValidationErrors(renderer);
}

TEST(GpuRenderer, CssvAndCpusvCountTheSameVolumes) {
  // Both draw the reference-edge silhouette's sides and caps, only in another order, so the
  // stencil counts and masks agree exactly.
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const char* spec : {"default", "cube-edge", "spheres:3x3:segments=16"}) {
    SCOPED_TRACE(spec);
    const Scene scene = loadScene(spec);
    const gpu::Rendering cssv = renderer.render(scene, kWidth, kHeight, test::singleFrame("cssv"));
    const gpu::Rendering cpusv = renderer.render(scene, kWidth, kHeight, test::singleFrame("cpusv"));
    const MaskComparison m = compareMasks(kWidth, kHeight, cpusv.masks.front(), cssv.masks.front());
    EXPECT_EQ(m.differing, 0u);
    // The OpenCL kernel's silhouette is the threads kernel's, so is its mask.
    gpu::MethodOptions openCl = test::singleFrame("cpusv");
    openCl.cpusv.kernel = SilhouetteKernel::OpenCl;
    const gpu::Rendering cpusvOpenCl = renderer.render(scene, kWidth, kHeight, openCl);
    EXPECT_EQ(compareMasks(kWidth, kHeight, cpusvOpenCl.masks.front(), cssv.masks.front()).differing, 0u);
    for (const char* stage : {gpu::stage::kSilhouette, gpu::stage::kSides, gpu::stage::kCaps, gpu::stage::kMask})
      EXPECT_EQ(cssv.stageMs.count(stage), 1u) << stage;
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuRenderer, CpusvReportsItsCpuStages) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const gpu::Rendering r = renderer.render(loadScene("cube-edge"), kWidth, kHeight, test::singleFrame("cpusv"));
  for (const char* stage : {gpu::stage::kSilhouetteCpu, gpu::stage::kVolumeCpu, gpu::stage::kUploadCpu,
                            gpu::stage::kSides, gpu::stage::kCaps, gpu::stage::kMask})
    EXPECT_EQ(r.stageMs.count(stage), 1u) << stage;
  test::expectNoValidationErrors(renderer);
}

TEST(GpuRenderer, AMissingFeatureIsNamedNotRenderedAround) {
  // The device has ray queries; the renderer is told to treat them as missing.
  gpu::Renderer renderer(gpu::DeviceOptions{"", true, {"rayQuery"}});
  try {
    renderer.render(loadScene("cube-edge"), kWidth, kHeight, test::singleFrame("rt"));
    FAIL() << "rt rendered without ray queries";
  } catch (const UnsupportedError& e) {
    EXPECT_NE(std::string(e.what()).find("method rt needs rayQuery"), std::string::npos) << e.what();
  }
  // The stencil methods do not need them.
  EXPECT_EQ(renderer.render(loadScene("cube-edge"), kWidth, kHeight, test::singleFrame("cssv")).masks.front().size(),
            size_t(kWidth) * kHeight);
  test::expectNoValidationErrors(renderer);
}

TEST(GpuRenderer, UnknownFeatureNameIsAnInputError) {
  try {
    gpu::Renderer renderer(gpu::DeviceOptions{"", false, {"warpDrive"}});
    FAIL() << "a renderer was created";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), gpu::input::kDisabledFeature);
    EXPECT_NE(std::string(e.what()).find("warpDrive"), std::string::npos) << e.what();
  }
}

TEST(GpuRenderer, CountingIsOnlyForStencilMethods) {
  gpu::Renderer& renderer = test::validatedRenderer();
  gpu::MethodOptions options = test::singleFrame("rt");
  options.stencil.counting = gpu::StencilOptions::Counting::ZPass;
  EXPECT_THROW(renderer.render(loadScene("cube-edge"), kWidth, kHeight, options), gpu::OptionError);
  EXPECT_FALSE(gpu::findMethod("rt").stencil());
  EXPECT_TRUE(gpu::findMethod("cssv").stencil());
}

// Every Method has its row in the registry, at its own index, and its name parses back to it.
TEST(GpuRenderer, EveryMethodIdHasItsTraitsAndName) {
  ASSERT_EQ(gpu::methodTraits().size(), gpu::kMethodCount);
  for (uint32_t i = 0; i < gpu::kMethodCount; ++i) {
    const gpu::Method method = gpu::Method(i);
    const gpu::MethodTraits& traits = gpu::methodTraits()[i];
    EXPECT_EQ(traits.method, method) << traits.name;
    EXPECT_EQ(&gpu::findMethod(method), &traits);
    EXPECT_EQ(gpu::methodName(method), traits.name);
    EXPECT_EQ(gpu::parseMethod(traits.name), method);
  }
  EXPECT_EQ(gpu::methodName(gpu::Method::TssvTriangleTwoPass), "tssv-triangle-two-pass");
  EXPECT_EQ(gpu::methodName(gpu::MethodOptions().method), "rt");
  try {
    gpu::parseMethod("warp");
    FAIL() << "warp parsed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), gpu::input::kMethod);
    EXPECT_NE(std::string(e.what()).find("cssv"), std::string::npos) << e.what();
  }
}

// --counting auto (the default) is z-pass: the camera's count and no caps.
TEST(GpuRenderer, DefaultCountingIsZPass) {
  gpu::Renderer& renderer = test::validatedRenderer();
  gpu::MethodOptions options = test::singleFrame("cssv");
  options.stencil.counting = gpu::MethodOptions().stencil.counting;
  ASSERT_EQ(options.stencil.counting, gpu::StencilOptions::Counting::Auto);
  const gpu::Rendering r = renderer.render(loadScene("cube-edge"), kWidth, kHeight, options);
  EXPECT_EQ(r.stageMs.count("camera_count"), 1u);
  EXPECT_EQ(r.stageMs.count(gpu::stage::kCaps), 0u);
  const gpu::Rendering zPass = renderer.render(loadScene("cube-edge"), kWidth, kHeight, test::singleFrame("cssv", true));
  EXPECT_EQ(zPass.masks, r.masks);
  const gpu::Rendering zFail = renderer.render(loadScene("cube-edge"), kWidth, kHeight, test::singleFrame("cssv"));
  EXPECT_EQ(zFail.stageMs.count(gpu::stage::kCaps), 1u);
}

TEST(GpuRenderer, ZPassAndZFailGiveTheSameMaskWithTheCameraInsideAVolume) {
  gpu::Renderer& renderer = test::validatedRenderer();
  // The camera under the middle sphere of spheres:3x3, between it and the ground, looking
  // sideways: its stencil count starts at 2 (both sides of the sphere lie between it and the light).
  Scene scene = loadScene("spheres:3x3:segments=16");
  const MeshRange& mesh = scene.meshes.at(4);
  Bounds middle;
  for (uint32_t t = mesh.firstTriangle; t < mesh.firstTriangle + mesh.triangleCount; ++t)
    for (int k = 0; k < 3; ++k) middle.extend(scene.positions[scene.triangles[t][k]]);
  const glm::vec3 away = glm::normalize(middle.center() - glm::vec3(scene.light));
  scene.camera.position = middle.center() + 1.3f * glm::length(middle.extent()) * 0.5f * away;
  scene.camera.direction = glm::vec3(1.0f, -0.3f, 0.4f);
  for (const char* method : {"cssv", "cpusv"}) {
    SCOPED_TRACE(method);
    gpu::MethodOptions zFail = test::singleFrame(method);
    gpu::MethodOptions zPass = zFail;
    zPass.stencil.counting = gpu::StencilOptions::Counting::ZPass;
    const gpu::Rendering fail = renderer.render(scene, kWidth, kHeight, zFail);
    const gpu::Rendering pass = renderer.render(scene, kWidth, kHeight, zPass);
    uint64_t shadowed = 0;
    for (const uint8_t m : fail.masks.front()) shadowed += m == 0;
    EXPECT_GT(shadowed, 0u);
    EXPECT_EQ(compareMasks(kWidth, kHeight, fail.masks.front(), pass.masks.front()).differing, 0u);
    EXPECT_EQ(pass.stageMs.count("camera_count"), 1u);
    EXPECT_EQ(pass.stageMs.count(gpu::stage::kCaps), 0u);
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuRenderer, ShadesOnTheGpuAsTheCpuShades) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("default");
  const gpu::Rendering r = renderer.render(scene, kWidth, kHeight, test::singleFrame("cssv"));
  const Image cpu = shadeGBuffer(r.gbuffer, r.masks.front(), triangleBaseColors(scene), scene.light);
  ASSERT_EQ(r.shaded.pixels.size(), cpu.pixels.size());
  int worst = 0;
  for (size_t i = 0; i < cpu.pixels.size(); ++i) worst = std::max(worst, std::abs(int(r.shaded.pixels[i]) - int(cpu.pixels[i])));
  // Float rounding of pow and of the 8-bit base colour may move a value by one step.
  EXPECT_LE(worst, 1);
  EXPECT_EQ(r.stageMs.count(gpu::stage::kShading), 1u);
  EXPECT_NEAR(r.stageMs.at(gpu::stage::kShadow),
              r.stageMs.at(gpu::stage::kTotal) - r.stageMs.at(gpu::stage::kGBuffer) - r.stageMs.at(gpu::stage::kShading),
              1e-9);
}

// --gbuffer-planes: the plane of each triangle computed per vertex (non-indexed draw, flat), per
// fragment, or per pixel after a visibility pass gives the same G-buffer bits, so the same masks
// and shaded image. A camera far from the scene's centre and grazing views (spheres' silhouettes)
// exercise the rounding of the planes.
TEST(GpuRenderer, GBufferPlanesPerVertexPerFragmentAndPerPixelGiveTheSameBits) {
  using Planes = gpu::FrameOptions::GBufferPlanes;
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const char* spec : {"default", "spheres:3x3:segments=16"}) {
    SCOPED_TRACE(spec);
    Scene scene = loadScene(spec);
    for (const float distance : {1.0f, 3.0f}) {
      scene.camera.position = scene.bounds().center() + distance * (scene.camera.position - scene.bounds().center());
      gpu::MethodOptions fragment = test::singleFrame("cssv");
      fragment.frame.gbufferPlanes = Planes::Fragment;
      const gpu::Rendering a = renderer.render(scene, kWidth, kHeight, fragment);
      uint64_t hits = 0;
      for (const uint32_t t : a.gbuffer.triangle) hits += t != GBuffer::kNoHit;
      EXPECT_GT(hits, uint64_t(kWidth) * kHeight / 32);
      EXPECT_LT(hits, uint64_t(kWidth) * kHeight);
      for (const Planes planes : {Planes::Vertex, Planes::Visibility}) {
        SCOPED_TRACE(int(planes));
        gpu::MethodOptions other = fragment;
        other.frame.gbufferPlanes = planes;
        const gpu::Rendering b = renderer.render(scene, kWidth, kHeight, other);
        EXPECT_EQ(a.gbuffer.triangle, b.gbuffer.triangle);
        EXPECT_EQ(a.gbuffer.position, b.gbuffer.position);
        EXPECT_EQ(a.gbuffer.normal, b.gbuffer.normal);
        EXPECT_EQ(a.masks, b.masks);
        EXPECT_EQ(a.shaded.pixels, b.shaded.pixels);
      }
    }
  }
  test::expectNoValidationErrors(renderer);
}

// The G-buffer images are not cleared (their background is undefined on the GPU): a frame whose
// background holds the samples of the session's previous frame still reads back zero positions
// and normals there, every --gbuffer-planes way.
TEST(GpuRenderer, GBufferBackgroundReadsBackZeroAfterAFrameThatHitThere) {
  using Planes = gpu::FrameOptions::GBufferPlanes;
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  Camera far = scene.camera;
  far.position = scene.bounds().center() + 3.0f * (scene.camera.position - scene.bounds().center());
  for (const Planes planes : {Planes::Vertex, Planes::Fragment, Planes::Visibility}) {
    SCOPED_TRACE(int(planes));
    gpu::MethodOptions options = test::singleFrame("cssv");
    options.frame.gbufferPlanes = planes;
    gpu::Session session = renderer.open(scene, kWidth, kHeight, options);
    const gpu::Rendering near = session.render({scene.camera, {scene.light}});
    const gpu::Rendering away = session.render({far, {scene.light}});
    uint64_t uncovered = 0;
    for (size_t i = 0; i < away.gbuffer.triangle.size(); ++i) {
      if (away.gbuffer.triangle[i] != GBuffer::kNoHit) continue;
      uncovered += near.gbuffer.triangle[i] != GBuffer::kNoHit;
      EXPECT_EQ(away.gbuffer.position[i], glm::vec3(0.0f)) << "pixel " << i;
      EXPECT_EQ(away.gbuffer.normal[i], glm::vec3(0.0f)) << "pixel " << i;
    }
    EXPECT_GT(uncovered, uint64_t(kWidth) * kHeight / 16);
  }
  test::expectNoValidationErrors(renderer);
}

// --shading-group: a compute pass in rows of 64 pixels (kWidth = 96 leaves a partial group per row)
// or 8x8 tiles, or a fragment pass, shade the same image, with one light and with two.
TEST(GpuRenderer, ShadingGroupShapesShadeTheSameImage) {
  using Group = gpu::FrameOptions::ShadingGroup;
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  // The scene's point light, then with a directional one (two mask layers).
  for (const std::vector<glm::vec4>& lights : {std::vector{scene.light}, std::vector{scene.light, glm::vec4(0.4f, 1.0f, 0.3f, 0.0f)}}) {
    SCOPED_TRACE(lights.size());
    const gpu::FrameView views{scene.camera, lights};
    gpu::MethodOptions tiles = test::singleFrame("cssv");
    tiles.frame.shadingGroup = Group::Tile8x8;
    const gpu::Rendering a = renderer.render(scene, kWidth, kHeight, tiles, views);
    for (const std::vector<uint8_t>& mask : a.masks) {
      uint64_t lit = 0;
      for (const uint8_t m : mask) lit += m;
      EXPECT_GT(lit, 0u);
      EXPECT_LT(lit, uint64_t(kWidth) * kHeight);
    }
    for (const Group group : {Group::Row64, Group::Fragment}) {
      SCOPED_TRACE(int(group));
      gpu::MethodOptions other = tiles;
      other.frame.shadingGroup = group;
      const gpu::Rendering b = renderer.render(scene, kWidth, kHeight, other, views);
      EXPECT_EQ(a.masks, b.masks);
      EXPECT_EQ(a.shaded.pixels, b.shaded.pixels);
    }
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuRenderer, CameraPathTimesEveryFrameAndMatchesSingleViews) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("default");
  std::vector<gpu::FrameView> cameras(3, gpu::FrameView{scene.camera, {scene.light}});
  cameras[1].camera.position += glm::vec3(0.5f, 0.0f, 0.0f);
  cameras[2].camera.position += glm::vec3(0.0f, 0.5f, 0.0f);
  uint32_t calls = 0, lastDone = 0, lastTotal = 0;
  gpu::MethodOptions options = test::singleFrame("cssv");
  options.warmupFrames = 1;
  const gpu::PathTimes times = renderer.renderPath(scene, kWidth, kHeight, options, cameras, 2, [&](uint32_t done, uint32_t total) {
    ++calls;
    lastDone = done;
    lastTotal = total;
  });
  EXPECT_EQ(calls, 1u + 3u * 2u);
  EXPECT_EQ(lastDone, lastTotal);
  ASSERT_EQ(times.frameStageMs.size(), 3u);
  for (const auto& frame : times.frameStageMs)
    for (const char* stage : {gpu::stage::kGBuffer, gpu::stage::kSilhouette, gpu::stage::kSides, gpu::stage::kCaps,
                              gpu::stage::kMask, gpu::stage::kShading, gpu::stage::kShadow, gpu::stage::kTotal})
      EXPECT_EQ(frame.count(stage), 1u) << stage;
  EXPECT_GT(times.memoryBytes.at("cssv"), 0u);
  EXPECT_THROW(renderer.renderPath(scene, kWidth, kHeight, options, {}, 1), std::invalid_argument);
  test::expectNoValidationErrors(renderer);
}

}  // namespace
}  // namespace sombra
