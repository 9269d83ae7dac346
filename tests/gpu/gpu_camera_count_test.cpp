// Z-pass adds the camera's own count to every pixel, so a camera-to-light segment through an edge
// or vertex shared by several triangles must count that crossing exactly once: counted twice (or
// not at all) it inverts the whole frame. The scenes put the segment exactly through the shared
// diagonal of a quad and through the shared vertex of a fan, along the y axis so that the
// projected coordinates are exact; every stencil method's z-pass mask must then match the exact
// reference away from shadow boundaries, as its z-fail mask does.
//
// The cube-edge case (light straight above an edge) is left out: a camera on the line from the
// light through the edge lies in the plane of a side quad, which it sees edge-on, so half of its
// view is on the wrong side of that volume whatever its count.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "reference/hand_scenes.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/reference_comparison.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 64;
constexpr uint32_t kHeight = 48;

const std::vector<std::string> kMethods = {"cssv", "hssv", "gssv", "tssv", "tssv-triangle-two-pass",
                                           "tssv-triangle-single-pass", "cpusv", "vssv"};

// Light and camera on the y axis, the camera under the occluder at y = 1 and so inside one
// volume, looking down at the ground across the occluder's shadow boundary.
void placeOnAxis(Scene& scene) {
  scene.light = {0.0f, 10.0f, 0.0f, 1.0f};
  scene.camera.position = {0.0f, 0.5f, 0.0f};
  scene.camera.direction = {0.0f, -1.0f, -1.0f};
  scene.camera.up = {0.0f, 1.0f, 0.0f};
  scene.camera.fovYDegrees = 50.0f;
}

// The ground and a square occluder whose shared diagonal (-1, 1, -1) - (1, 1, 1) holds (0, 1, 0).
Scene diagonalScene() {
  Scene scene = test::groundAndOccluder({0.0f, 10.0f, 0.0f, 1.0f});
  scene.name = "segment-through-diagonal";
  placeOnAxis(scene);
  return scene;
}

// The ground and a non-planar fan of six triangles around (0, 1, 0), one wound the other way.
Scene fanScene() {
  Scene scene;
  scene.name = "segment-through-fan-vertex";
  const float g = test::kGroundHalf;
  test::addQuad(scene, "ground", {-g, 0, -g}, {g, 0, -g}, {g, 0, g}, {-g, 0, g}, true);
  const auto center = uint32_t(scene.positions.size());
  scene.positions.push_back({0.0f, 1.0f, 0.0f});
  constexpr uint32_t kRim = 6;
  for (uint32_t k = 0; k < kRim; ++k) {
    const float a = 2.0f * float(M_PI) * float(k) / float(kRim);
    scene.positions.push_back({std::cos(a), k % 2 == 0 ? 1.2f : 0.9f, std::sin(a)});
  }
  const auto first = uint32_t(scene.triangles.size());
  for (uint32_t k = 0; k < kRim; ++k) {
    const uint32_t a = center + 1 + k, b = center + 1 + (k + 1) % kRim;
    scene.triangles.push_back(k == 2 ? glm::uvec3(center, a, b) : glm::uvec3(center, b, a));
  }
  scene.meshes.push_back({"fan", first, kRim, glm::vec3(0.8f)});
  placeOnAxis(scene);
  return scene;
}

// Every method's mask under each of `countings` matches the referee away from boundaries.
void expectExact(const Scene& scene, const std::vector<std::string>& countings) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const ExactReferee referee(scene);
  for (const std::string& method : kMethods) {
    for (const std::string& counting : countings) {
      SCOPED_TRACE(method + " " + counting);
      gpu::MethodOptions options = test::singleFrame(method);
      gpu::setOptionValue(options, gpu::MethodOption::Counting, counting);
      const gpu::Rendering r = renderer.render(scene, kWidth, kHeight, options);
      const ReferenceComparison m = compareWithReference(referee, scene.camera, scene.light, r.gbuffer, r.masks.front());
      EXPECT_GT(m.comparedPixels, kWidth * kHeight / 2);
      EXPECT_TRUE(m.elsewhere.empty()) << m.elsewhere.size() << " of " << m.comparedPixels << " pixels wrong";
    }
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuCameraCount, SegmentThroughASharedDiagonalCountsOnce) {
  expectExact(diagonalScene(), {"zfail", "zpass", "auto"});
}

TEST(GpuCameraCount, SegmentThroughAVertexSharedByAFanCountsOnce) {
  expectExact(fanScene(), {"zfail", "zpass", "auto"});
}

}  // namespace
}  // namespace sombra
