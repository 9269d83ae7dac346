// Every precise GPU method against the CPU reference traced from the GPU G-buffer's own points:
// among samples whose visible side faces the light, no mismatch away from a reference shadow
// boundary and fewer than 0.05% of the image next to one.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/shadow_tracer.hpp"
#include "sombra/scene/load.hpp"

namespace sombra {
namespace {

constexpr uint32_t kSize = 256;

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
  return {named("default", "default", false),
          named("cube-edge", "cube-edge", false),
          named("spheres", "spheres:3x3:segments=16", false),
          cameraInShadow(),
          named("teapot", "utah-teapot/teapot.obj", true),
          named("npm-bunny", "stanford-bunny/npm-bunny-converted.obj", true),
          sponza};
}

// Whether the side of `triangle` that the camera sees faces the light, by the exact sign of its
// plane in double precision: a face seen edge-on by the light (cube-edge) faces neither way.
bool facesLight(const Scene& scene, uint32_t triangle) {
  const glm::uvec3& t = scene.triangles[triangle];
  const glm::dvec3 a(scene.positions[t[0]]);
  const glm::dvec3 n = glm::cross(glm::dvec3(scene.positions[t[1]]) - a, glm::dvec3(scene.positions[t[2]]) - a);
  const glm::dvec4 light(scene.light);
  const double towardsLight = glm::dot(n, glm::dvec3(light) - a * light.w);
  const double towardsCamera = glm::dot(n, glm::dvec3(scene.camera.position) - a);
  return towardsLight * towardsCamera > 0.0;
}

class GpuExactness : public ::testing::TestWithParam<std::string> {};

TEST_P(GpuExactness, MatchesReferenceOnGpuGBuffer) {
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    if (c.file && !std::filesystem::exists(std::string(SOMBRA_SCENES_DIR) + "/" + c.spec)) {
      std::printf("%s: %s missing, skipped\n", c.name.c_str(), c.spec.c_str());
      continue;
    }
    const Scene scene = loadCase(c);
    gpu::MethodOptions options;
    options.method = GetParam();
    options.warmupFrames = 0;
    options.measuredFrames = 1;
    const gpu::Rendering r = renderer.render(scene, kSize, kSize, options);
    const GBuffer& g = r.gbuffer;
    ASSERT_EQ(r.mask.size(), size_t(kSize) * kSize);

    const EmbreeScene embree(scene);
    if (c.cameraInShadow) {
      ASSERT_EQ(traceShadowMask(embree, {scene.camera.position}, {0u}, scene.light)[0], 0) << "camera is lit";
    }
    const std::vector<uint8_t> reference = traceShadowMask(embree, g.position, g.triangle, scene.light, nullptr, kSize);
    // Samples whose visible side faces away from the light are shadowed by every method; they
    // are left out by giving them the reference's value.
    std::vector<uint8_t> compared = r.mask;
    uint64_t surface = 0, facing = 0, referenceLit = 0;
    for (size_t i = 0; i < compared.size(); ++i) {
      if (g.triangle[i] == GBuffer::kNoHit) continue;
      ++surface;
      if (facesLight(scene, g.triangle[i])) {
        ++facing;
        referenceLit += reference[i];
      } else {
        compared[i] = reference[i];
      }
    }
    const MaskComparison m = compareMasks(kSize, kSize, reference, compared);
    std::printf("%s %s: %llu surface, %llu facing the light (%llu lit), %llu differ: %llu missing, %llu extra shadow, "
                "%llu next to a boundary\n",
                GetParam().c_str(), c.name.c_str(), (unsigned long long)surface, (unsigned long long)facing,
                (unsigned long long)referenceLit, (unsigned long long)m.differing, (unsigned long long)m.missingShadow,
                (unsigned long long)m.extraShadow, (unsigned long long)m.differingNearBoundary);
    EXPECT_GT(facing, 0u);
    EXPECT_EQ(m.differing - m.differingNearBoundary, 0u);
    EXPECT_LT(double(m.differingNearBoundary), 0.0005 * double(m.pixels));
  }
  test::expectNoValidationErrors(renderer);
}

INSTANTIATE_TEST_SUITE_P(Methods, GpuExactness, ::testing::ValuesIn(gpu::methodNames()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace sombra
