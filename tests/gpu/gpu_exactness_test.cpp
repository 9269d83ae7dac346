// Every precise GPU method against the exact referee on the GPU G-buffer's own triangles: among
// compared samples, no mismatch away from a shadow boundary and fewer than 0.05% of the image next
// to one (leaving out samples off their own triangle, the rasterizer's doing).
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "missing_scenes.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/reference/shadow_tracer.hpp"
#include "sombra/scene/load.hpp"

namespace sombra {
namespace {

constexpr uint32_t kSize = 256;
// The per-triangle volumes (tssv-triangle-*) draw one volume per triangle: on lavapipe the
// dragon's 871k took 912 of the single pass' 998 s (load average 7-8). They are judged on the
// scenes up to Sibenik's 75k triangles; every other method takes the dragon too.
constexpr size_t kPerTriangleVolumesMaxTriangles = 100000;

struct Case {
  std::string name;
  std::string spec;  // procedural spec or file under SOMBRA_SCENES_DIR
  bool file = false;
  // Applied after loading when set.
  bool customView = false;
  bool cameraInShadow = false;  // the test checks that the reference shadows the camera position
  glm::vec4 light{0.0f};
  Camera camera;
};

Scene loadCase(const Case& c) {
  Scene scene = loadScene(c.file ? std::string(SOMBRA_SCENES_DIR) + "/" + c.spec : c.spec);
  if (c.customView) {
    scene.light = c.light;
    scene.camera = c.camera;
  }
  return scene;
}

// A camera on the axis from the light through the centre of the middle sphere of spheres:3x3,
// 1.3 radii beyond the centre: inside that sphere's shadow volume, looking out over the ground
// past the edge of the shadow.
Case cameraInShadow() {
  Case c;
  c.name = "camera-in-shadow";
  c.spec = "spheres:3x3:segments=16";
  const Scene scene = loadScene(c.spec);
  Bounds middle;
  const MeshRange& mesh = scene.meshes.at(4);
  for (uint32_t t = mesh.firstTriangle; t < mesh.firstTriangle + mesh.triangleCount; ++t)
    for (int k = 0; k < 3; ++k) middle.extend(scene.positions[scene.triangles[t][k]]);
  const glm::vec3 away = glm::normalize(middle.center() - glm::vec3(scene.light));
  c.customView = c.cameraInShadow = true;
  c.light = scene.light;
  c.camera.position = middle.center() + 1.3f * away;
  c.camera.direction = glm::vec3(1.0f, -0.3f, 0.4f);
  c.camera.fovYDegrees = 70.0f;
  return c;
}

std::vector<Case> cases() {
  Case sponza;
  sponza.name = "sponza-light-inside";
  sponza.spec = "sponza-dabrovic/sponza.obj";
  sponza.file = sponza.customView = true;
  sponza.light = glm::vec4(0.0f, 12.0f, 0.0f, 1.0f);
  sponza.camera.position = glm::vec3(-14.0f, 3.0f, 0.0f);
  sponza.camera.direction = glm::vec3(1.0f, 0.15f, 0.0f);
  sponza.camera.fovYDegrees = 70.0f;
  const auto named = [](const std::string& name, const std::string& spec, bool file) {
    Case c;
    c.name = name;
    c.spec = spec;
    c.file = file;
    return c;
  };
  // Sibenik's nave: the light in the middle of the church, the camera at one end looking along it.
  Case sibenik = named("sibenik-light-inside", "sibenik/sibenik.obj", true);
  if (std::filesystem::exists(std::string(SOMBRA_SCENES_DIR) + "/" + sibenik.spec)) {
    const Bounds b = loadScene(std::string(SOMBRA_SCENES_DIR) + "/" + sibenik.spec).bounds();
    const glm::vec3 size = b.max - b.min;
    sibenik.customView = true;
    sibenik.light = glm::vec4(b.center() - glm::vec3(0.0f, 0.16f * size.y, 0.0f), 1.0f);
    const int along = size.x >= size.z ? 0 : 2;
    sibenik.camera.position = b.center() - glm::vec3(0.0f, 0.26f * size.y, 0.0f);
    sibenik.camera.position[along] -= 0.35f * size[along];
    sibenik.camera.direction = glm::vec3(0.0f);
    sibenik.camera.direction[along] = 1.0f;
    sibenik.camera.fovYDegrees = 70.0f;
  }
  // A directional light (w = 0): sides meet at one point at infinity, no dark caps.
  Case directional = named("spheres-directional", "spheres:3x3:segments=16", false);
  directional.customView = true;
  directional.light = glm::vec4(0.4f, 1.0f, 0.3f, 0.0f);
  directional.camera = loadScene(directional.spec).camera;
  return {named("default", "default", false),
          named("cube-edge", "cube-edge", false),
          named("spheres", "spheres:3x3:segments=16", false),
          cameraInShadow(),
          directional,
          named("teapot", "utah-teapot/teapot.obj", true),
          named("npm-bunny", "stanford-bunny/npm-bunny-converted.obj", true),
          sponza,
          sibenik,
          named("dragon", "stanford-dragon/dragon_vrip.ply", true)};
}

class GpuExactness : public ::testing::TestWithParam<std::string> {};

TEST_P(GpuExactness, MatchesReferenceOnGpuGBuffer) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const std::string method = GetParam().substr(0, GetParam().find('+'));
  const bool zPass = GetParam() != method;
  const bool perTriangleVolumes = method.rfind("tssv-triangle-", 0) == 0;
  test::MissingScenes missing;
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    if (c.file && !missing.present(std::string(SOMBRA_SCENES_DIR) + "/" + c.spec)) continue;
    const Scene scene = loadCase(c);
    if (perTriangleVolumes && scene.triangles.size() > kPerTriangleVolumesMaxTriangles) continue;
    const gpu::Rendering r = renderer.render(scene, kSize, kSize, test::singleFrame(method, zPass));
    const GBuffer& g = r.gbuffer;
    ASSERT_EQ(r.masks.front().size(), size_t(kSize) * kSize);

    if (c.cameraInShadow) {
      ASSERT_EQ(traceShadowMask(EmbreeScene(scene), {scene.camera.position}, {0u}, scene.light)[0], 0) << "camera is lit";
    }
    const ExactReferee referee(scene);
    const ReferenceComparison m = compareWithReference(referee, scene.camera, scene.light, g, r.masks.front());
    uint64_t referenceLit = 0;
    for (size_t i = 0; i < m.reference.size(); ++i) referenceLit += g.triangle[i] != GBuffer::kNoHit && m.reference[i];
    const uint64_t boundary = m.mask.differingNearBoundary + m.differingBoundaryInPixel - m.differingOffOwnTriangle;
    std::printf("%s %s: %llu surface, %llu facing the light, %llu lit, %llu differ: %llu missing, %llu extra shadow; "
                "%llu next to a boundary, %llu at one inside the pixel (%llu samples off their triangle), %llu elsewhere\n",
                GetParam().c_str(), c.name.c_str(), (unsigned long long)m.surfacePixels,
                (unsigned long long)m.comparedPixels, (unsigned long long)referenceLit,
                (unsigned long long)m.mask.differing, (unsigned long long)m.mask.missingShadow,
                (unsigned long long)m.mask.extraShadow, (unsigned long long)m.mask.differingNearBoundary,
                (unsigned long long)m.differingBoundaryInPixel, (unsigned long long)m.differingOffOwnTriangle,
                (unsigned long long)m.elsewhere.size());
    EXPECT_GT(m.comparedPixels, 0u);
    EXPECT_GT(referenceLit, 0u);
    EXPECT_TRUE(m.elsewhere.empty()) << "first at pixel " << (m.elsewhere.empty() ? 0 : m.elsewhere[0] % kSize) << ", "
                                     << (m.elsewhere.empty() ? 0 : m.elsewhere[0] / kSize);
    EXPECT_LT(double(boundary), 0.0005 * double(m.mask.pixels));
  }
  test::expectNoValidationErrors(renderer);
  missing.skipIfAny();
}

INSTANTIATE_TEST_SUITE_P(Methods, GpuExactness, ::testing::ValuesIn(test::methodVariants()),
                         [](const auto& info) { return test::variantTestName(info.param); });

}  // namespace
}  // namespace sombra
