// Every precise GPU method with point lights exactly on the geometry (reference/light_on_geometry.hpp:
// inside a face, on an edge, on a vertex): against the CPU reference traced from the GPU G-buffer,
// no mismatch away from a reference shadow boundary. The light-plane rule of shadow_tracer.hpp is
// what makes them agree.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "reference/light_on_geometry.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/load.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 128;
constexpr uint32_t kHeight = 96;

struct SceneLights {
  std::string spec;
  std::vector<test::GeometryLight> lights;
};

// The lights of light_on_geometry.hpp on each scene, and on the box the ones of the issue: on the
// ground inside a triangle, on a ground corner, on the middle of a top edge.
const std::vector<SceneLights>& sceneLights() {
  static const std::vector<SceneLights> all = [] {
    std::vector<SceneLights> scenes;
    for (const char* spec : {"box", "cube-edge", "default", "spheres:3x3:segments=16"}) {
      const Scene scene = loadScene(spec);
      const EmbreeScene embree(scene);
      scenes.push_back({spec, test::lightsOnGeometry(scene, traceGBuffer(embree, scene, scene.camera, kWidth, kHeight))});
      if (scenes.back().spec == "box") {
        auto& lights = scenes.back().lights;
        lights.push_back({"on the ground", glm::vec4(2.0f, 0.0f, 2.0f, 1.0f)});
        lights.push_back({"on a ground corner", glm::vec4(scene.positions[scene.triangles[12].z], 1.0f)});
        lights.push_back({"on a top edge of the box", glm::vec4(0.0f, 2.0f, 1.0f, 1.0f)});
      }
    }
    return scenes;
  }();
  return all;
}

class GpuLightOnGeometry : public ::testing::TestWithParam<std::string> {};

TEST_P(GpuLightOnGeometry, MatchesReferenceAwayFromBoundaries) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const std::string method = GetParam().substr(0, GetParam().find('+'));
  const bool zPass = GetParam() != method;
  // The single-pass triangle volumes are slow on a software device (10 s for all four scenes on
  // lavapipe): the two small scenes only.
  const size_t sceneCount = method == "tssv-triangle-single-pass" ? 2 : sceneLights().size();
  uint64_t compared = 0;
  for (size_t s = 0; s < sceneCount; ++s) {
    const SceneLights& c = sceneLights()[s];
    ASSERT_EQ(c.lights.size(), c.spec == "box" ? 6u : 3u) << c.spec;
    Scene scene = loadScene(c.spec);
    const ExactReferee referee(scene);
    for (const test::GeometryLight& l : c.lights) {
      SCOPED_TRACE(c.spec + ", light " + l.where);
      scene.light = l.light;
      const gpu::Rendering r = renderer.render(scene, kWidth, kHeight, test::singleFrame(method, zPass));
      const ReferenceComparison m = compareWithReference(referee, scene.camera, scene.light, r.gbuffer, r.masks.front());
      std::printf("%s %s, light %s: %llu compared, %llu differ, %llu next to a boundary, %llu at one inside the "
                  "pixel, %llu elsewhere\n",
                  GetParam().c_str(), c.spec.c_str(), l.where.c_str(), (unsigned long long)m.comparedPixels,
                  (unsigned long long)m.mask.differing, (unsigned long long)m.mask.differingNearBoundary,
                  (unsigned long long)m.differingBoundaryInPixel, (unsigned long long)m.elsewhere.size());
      compared += m.comparedPixels;
      EXPECT_TRUE(m.elsewhere.empty()) << m.elsewhere.size() << " pixels, first at "
                                       << (m.elsewhere.empty() ? 0 : m.elsewhere[0] % kWidth) << ", "
                                       << (m.elsewhere.empty() ? 0 : m.elsewhere[0] / kWidth);
    }
  }
  EXPECT_GT(compared, 0u);
  test::expectNoValidationErrors(renderer);
}

INSTANTIATE_TEST_SUITE_P(Methods, GpuLightOnGeometry, ::testing::ValuesIn(test::methodVariants()),
                         [](const auto& info) { return test::variantTestName(info.param); });

}  // namespace
}  // namespace sombra
