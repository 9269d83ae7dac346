// Scenes and images past the device's limits. spheres:70x70 has 4.7M triangles and
// 7M edge instances, so one invocation per instance needs 110,251 work groups of 64, more than
// maxComputeWorkGroupCount[0] = 65,535 allows in one row. The silhouette and camera-count
// dispatches must split into rows that still cover every instance: zero validation errors, and
// the mask exact against the reference at a tiny size. The camera looks at a corner of the grid,
// where shadows span pixels (seen whole, the grid's shadows are smaller than a pixel), but every
// instance still gets its silhouette test and every volume is drawn.
#include <algorithm>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/scene/procedural.hpp"

namespace sombra {
namespace {

constexpr uint32_t kSize = 32;

TEST(GpuDeviceLimits, MillionsOfEdgesStayWithinDispatchLimits) {
  Scene scene = makeProceduralScene("spheres:70x70");
  ASSERT_GT(scene.triangles.size(), 4'000'000u);
  const Bounds bounds = scene.bounds();
  scene.camera.position = {bounds.min.x - 3.0f, 8.0f, bounds.min.z - 3.0f};
  scene.camera.direction = glm::vec3(bounds.min.x + 9.0f, 0.0f, bounds.min.z + 9.0f) - scene.camera.position;
  scene.camera.up = {0.0f, 1.0f, 0.0f};
  const ExactReferee referee(scene);
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const bool zPass : {false, true}) {
    SCOPED_TRACE(zPass ? "z-pass" : "z-fail");
    const gpu::Rendering r = renderer.render(scene, kSize, kSize, test::singleFrame("cssv", zPass));
    const ReferenceComparison m = compareWithReference(referee, scene.camera, scene.light, r.gbuffer, r.masks.front());
    EXPECT_GT(m.comparedPixels, kSize * kSize / 2);
    EXPECT_GT(std::count(m.reference.begin(), m.reference.end(), 0), 10);
    EXPECT_TRUE(m.elsewhere.empty()) << m.elsewhere.size() << " of " << m.comparedPixels << " pixels wrong";
  }
  test::expectNoValidationErrors(renderer);
}

// No device has images a million pixels wide: creation fails naming the limit, before any allocation.
TEST(GpuDeviceLimits, ImagesWiderThanTheDeviceAllowsNameTheLimit) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("cube-edge");
  try {
    renderer.render(scene, 1u << 20, 1, test::singleFrame("cssv"));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("1048576x1 image exceeds maxImageDimension2D"), std::string::npos) << e.what();
  }
  test::expectNoValidationErrors(renderer);
}

}  // namespace
}  // namespace sombra
