// Finite extrusion (--extrusion finite) and the scissor around the scene's box (--scissor box),
// both the default: under z-pass the sides are clipped to the faces of the scene's box that have
// the camera inside, and every counting draws within the box's projection. With the camera inside
// the box, outside it and far from it, and lights inside it, above it, far away and directional,
// every method with separate sides gives the same mask as with sides to infinity in the whole
// image, bit for bit, under z-pass and (the scissor) z-fail, and no mismatch with the CPU
// reference away from a shadow boundary.
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/load.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 128;
constexpr uint32_t kHeight = 96;

struct Case {
  std::string where;
  Camera camera;
  bool cameraInside;
  glm::vec4 light;
};

Bounds meshBounds(const Scene& scene, size_t mesh) {
  const MeshRange& m = scene.meshes.at(mesh);
  Bounds b;
  for (uint32_t t = m.firstTriangle; t < m.firstTriangle + m.triangleCount; ++t)
    for (int k = 0; k < 3; ++k) b.extend(scene.positions[scene.triangles[t][k]]);
  return b;
}

// spheres:3x3: meshes 0-8 are the spheres (4 the middle one), then the ground.
std::vector<Case> cases(const Scene& scene) {
  Bounds box;
  for (const glm::vec3& p : scene.positions) box.extend(p);
  const glm::vec3 c = box.center();
  const float d = box.diagonal();
  const Bounds corner = meshBounds(scene, 0), next = meshBounds(scene, 1), middle = meshBounds(scene, 4);
  const float radius = 0.5f * corner.extent().x;
  // Inside the box: low between the first two spheres, looking across the grid.
  Camera inside = scene.camera;
  inside.position = 0.5f * (corner.center() + next.center()) - glm::vec3(0.0f, 0.8f * radius, 0.0f);
  inside.direction = glm::vec3(1.0f, -0.2f, 0.3f);
  // Inside the box, between the spheres: amid four of them.
  const glm::vec3 between = 0.5f * (corner.center() + middle.center());
  // Far from the box: it covers a small part of the image, the rest is outside the scissor.
  Camera far = scene.camera;
  far.position -= 1.5f * d * glm::normalize(far.direction);
  const std::vector<std::tuple<const char*, Camera, bool>> cameras = {
      {"camera outside", scene.camera, false}, {"camera far", far, false}, {"camera inside", inside, true}};
  std::vector<Case> all;
  for (const auto& [name, camera, in] : cameras) {
    const std::string n(name);
    all.push_back({n + ", light inside the box", camera, in, glm::vec4(between, 1.0f)});
    all.push_back({n + ", light above the box", camera, in, glm::vec4(c + glm::vec3(0.2f, 1.5f, 0.1f) * d, 1.0f)});
    all.push_back({n + ", light far away", camera, in, glm::vec4(c + glm::vec3(300.0f, 700.0f, 200.0f) * d, 1.0f)});
    all.push_back({n + ", directional light", camera, in, glm::vec4(0.3f, 1.0f, 0.4f, 0.0f)});
  }
  return all;
}

class GpuFiniteExtrusion : public ::testing::TestWithParam<std::string> {};

TEST_P(GpuFiniteExtrusion, SameMaskAsInfiniteSidesInTheWholeImageAndExact) {
  gpu::Renderer& renderer = test::validatedRenderer();
  Scene scene = loadScene("spheres:3x3:segments=12");
  const ExactReferee referee(scene);
  for (const Case& c : cases(scene)) {
    SCOPED_TRACE(c.where);
    scene.camera = c.camera;
    scene.light = c.light;
    gpu::MethodOptions infinite = test::singleFrame(GetParam(), true);
    infinite.stencil.extrusion = gpu::StencilOptions::Extrusion::Infinite;
    infinite.stencil.scissor = gpu::StencilOptions::Scissor::Off;
    const gpu::Rendering finite = renderer.render(scene, kWidth, kHeight, test::singleFrame(GetParam(), true));
    const gpu::Rendering unclipped = renderer.render(scene, kWidth, kHeight, infinite);
    // Z-fail with and without the scissor (which cuts nothing with the camera inside the box).
    if (!c.cameraInside) {
      gpu::MethodOptions whole = test::singleFrame(GetParam());
      whole.stencil.scissor = gpu::StencilOptions::Scissor::Off;
      const gpu::Rendering zFail = renderer.render(scene, kWidth, kHeight, test::singleFrame(GetParam()));
      const gpu::Rendering zFailWhole = renderer.render(scene, kWidth, kHeight, whole);
      EXPECT_EQ(compareMasks(kWidth, kHeight, zFailWhole.masks.front(), zFail.masks.front()).differing, 0u);
    }
    uint64_t shadowed = 0, background = 0;
    for (const uint8_t m : finite.masks.front()) shadowed += m == 0;
    for (const uint32_t t : finite.gbuffer.triangle) background += t == GBuffer::kNoHit;
    EXPECT_GT(shadowed, 0u);
    EXPECT_LT(shadowed + background, uint64_t(kWidth) * kHeight);  // some lit samples too
    EXPECT_EQ(compareMasks(kWidth, kHeight, finite.masks.front(), unclipped.masks.front()).differing, 0u);
    const ReferenceComparison m = compareWithReference(referee, scene.camera, scene.light, finite.gbuffer, finite.masks.front());
    std::printf("%s %s: %llu shadowed, %llu compared, %llu elsewhere\n", GetParam().c_str(), c.where.c_str(),
                (unsigned long long)shadowed, (unsigned long long)m.comparedPixels,
                (unsigned long long)m.elsewhere.size());
    EXPECT_GT(m.comparedPixels, 0u);
    EXPECT_TRUE(m.elsewhere.empty()) << m.elsewhere.size() << " pixels";
  }
  test::expectNoValidationErrors(renderer);
}

INSTANTIATE_TEST_SUITE_P(Methods, GpuFiniteExtrusion,
                         ::testing::Values("cssv", "cpusv", "hssv", "gssv", "vssv", "tssv"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace sombra
