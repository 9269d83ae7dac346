// The geometry-shader, vertex-shader and tessellation stencil methods count the volumes of cssv:
// gssv and vssv draw the reference-edge silhouette's sides and caps as cssv does, so their masks
// are cssv's; tssv and the per-triangle methods draw other triangles for the same volumes
// (tessellated quads, volumes that sum to it), whose depths round differently where a side meets a
// surface, so they are held to what cssv is: no mismatch against the exact reference away from a
// shadow boundary.
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 96;
constexpr uint32_t kHeight = 64;

const std::vector<std::string> kTessellationMethods = {"tssv", "tssv-triangle-two-pass", "tssv-triangle-single-pass"};
const std::vector<const char*> kScenes = {"default", "cube-edge", "spheres:3x3:segments=16"};

void expectStages(const gpu::Rendering& rendering, bool zPass) {
  EXPECT_EQ(rendering.stageMs.count("mask"), 1u);
  EXPECT_EQ(rendering.stageMs.count("camera_count"), zPass ? 1u : 0u);
}

// Every method in `methods` draws cssv's triangles, so its mask is cssv's bit for bit.
void expectMaskOfCssv(const std::vector<const char*>& scenes, const std::vector<std::string>& methods) {
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const char* spec : scenes) {
    const Scene scene = loadScene(spec);
    for (const bool zPass : {false, true}) {
      SCOPED_TRACE(std::string(spec) + (zPass ? " z-pass" : " z-fail"));
      const gpu::Rendering cssv = renderer.render(scene, kWidth, kHeight, test::singleFrame("cssv", zPass));
      for (const std::string& method : methods) {
        SCOPED_TRACE(method);
        const gpu::Rendering r = renderer.render(scene, kWidth, kHeight, test::singleFrame(method, zPass));
        const MaskComparison m = compareMasks(kWidth, kHeight, cssv.masks.front(), r.masks.front());
        EXPECT_EQ(m.differing, 0u);
        expectStages(r, zPass);
      }
    }
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuStencilVariants, GssvGivesExactlyTheMaskOfCssv) { expectMaskOfCssv(kScenes, {"gssv"}); }

// vssv's vertex-stage sides are cssv's triangles too, the non-manifold fin of "default" included.
TEST(GpuStencilVariants, VssvGivesExactlyTheMaskOfCssv) { expectMaskOfCssv(kScenes, {"vssv"}); }

class TessellationVariant : public ::testing::TestWithParam<std::string> {};

TEST_P(TessellationVariant, MatchesReferenceAwayFromShadowBoundaries) {
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const char* spec : kScenes) {
    const Scene scene = loadScene(spec);
    const ExactReferee referee(scene);
    for (const bool zPass : {false, true}) {
      SCOPED_TRACE(std::string(spec) + (zPass ? " z-pass" : " z-fail"));
      const gpu::Rendering r = renderer.render(scene, kWidth, kHeight, test::singleFrame(GetParam(), zPass));
      const ReferenceComparison m = compareWithReference(referee, scene.camera, scene.light, r.gbuffer, r.masks.front());
      EXPECT_GT(m.comparedPixels, 0u);
      EXPECT_TRUE(m.elsewhere.empty()) << m.elsewhere.size() << " pixels, first at "
                                       << (m.elsewhere.empty() ? 0 : m.elsewhere[0] % kWidth) << ", "
                                       << (m.elsewhere.empty() ? 0 : m.elsewhere[0] / kWidth);
      expectStages(r, zPass);
    }
  }
  test::expectNoValidationErrors(renderer);
}

INSTANTIATE_TEST_SUITE_P(GpuStencilVariants, TessellationVariant, ::testing::ValuesIn(kTessellationMethods),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

TEST(GpuStencilVariants, TessellationMethodsNameTheMissingTessellationShader) {
  gpu::Renderer renderer(gpu::DeviceOptions{"", true, {"tessellationShader"}});
  const Scene scene = loadScene("cube-edge");
  for (const std::string& method : kTessellationMethods) {
    try {
      renderer.render(scene, kWidth, kHeight, test::singleFrame(method, false));
      ADD_FAILURE() << method << " rendered without tessellation shaders";
    } catch (const UnsupportedError& e) {
      const std::string expected = "method " + method + " needs tessellationShader";
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
  // The geometry-shader method does not need them.
  EXPECT_EQ(renderer.render(scene, kWidth, kHeight, test::singleFrame("gssv", false)).masks.front().size(), size_t(kWidth) * kHeight);
  test::expectNoValidationErrors(renderer);
}

}  // namespace
}  // namespace sombra
