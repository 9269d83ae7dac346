// The geometry-shader and tessellation stencil methods count the same volumes as cssv: gssv and
// tssv cast the reference-edge silhouette's sides and caps, tssv-triangle-two-pass per-triangle
// volumes that sum to it.
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/scene/load.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 96;
constexpr uint32_t kHeight = 64;

const std::vector<std::string> kVariants = {"gssv", "tssv", "tssv-triangle-two-pass"};

gpu::MethodOptions singleFrame(const std::string& method, bool zPass) {
  gpu::MethodOptions options;
  options.method = method;
  options.zPass = zPass;
  options.warmupFrames = 0;
  options.measuredFrames = 1;
  return options;
}

class StencilVariant : public ::testing::TestWithParam<std::string> {};

TEST_P(StencilVariant, GivesExactlyTheMaskOfCssv) {
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const char* spec : {"default", "cube-edge", "spheres:3x3:segments=16"}) {
    const Scene scene = loadScene(spec);
    for (const bool zPass : {false, true}) {
      SCOPED_TRACE(std::string(spec) + (zPass ? " z-pass" : " z-fail"));
      const gpu::Rendering cssv = renderer.render(scene, kWidth, kHeight, singleFrame("cssv", zPass));
      const gpu::Rendering variant = renderer.render(scene, kWidth, kHeight, singleFrame(GetParam(), zPass));
      const MaskComparison m = compareMasks(kWidth, kHeight, cssv.mask, variant.mask);
      EXPECT_EQ(m.differing, 0u);
      EXPECT_EQ(variant.stageMs.count("mask"), 1u);
      EXPECT_EQ(variant.stageMs.count("camera_count"), zPass ? 1u : 0u);
    }
  }
  test::expectNoValidationErrors(renderer);
}

INSTANTIATE_TEST_SUITE_P(GpuStencilVariants, StencilVariant, ::testing::ValuesIn(kVariants),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(GpuStencilVariants, TessellationMethodsNameTheMissingTessellationShader) {
  gpu::Renderer renderer(gpu::DeviceOptions{"", true, {"tessellationShader"}});
  const Scene scene = loadScene("cube-edge");
  for (const char* method : {"tssv", "tssv-triangle-two-pass"}) {
    try {
      renderer.render(scene, kWidth, kHeight, singleFrame(method, false));
      ADD_FAILURE() << method << " rendered without tessellation shaders";
    } catch (const std::runtime_error& e) {
      const std::string expected = std::string("method ") + method + " needs tessellationShader";
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
  // The geometry-shader method does not need them.
  EXPECT_EQ(renderer.render(scene, kWidth, kHeight, singleFrame("gssv", false)).mask.size(), size_t(kWidth) * kHeight);
  test::expectNoValidationErrors(renderer);
}

}  // namespace
}  // namespace sombra
