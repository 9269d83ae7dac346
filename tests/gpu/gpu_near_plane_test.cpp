// The near plane never hides what the camera sees (near_plane.hpp): a 10^5 ground with a plate a
// few units in front of the camera (a near plane at 1e-4 of the diagonal, 14 units, clipped it
// out of the G-buffer while compare still found every mask exact), and cameras touching the
// ground, which no near plane can show.
#include <string>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "reference/hand_scenes.hpp"
#include "sombra/gpu/input_names.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 96;
constexpr uint32_t kHeight = 72;
constexpr float kGroundHalf = 5e4f;

// Triangles 0, 1: the ground; 2, 3: a 1 x 1 plate standing 3 units in front of the camera.
Scene hugeGroundAndNearPlate() {
  Scene scene;
  scene.name = "huge-ground-near-plate";
  const float g = kGroundHalf;
  test::addQuad(scene, "ground", {-g, 0, -g}, {g, 0, -g}, {g, 0, g}, {-g, 0, g});
  test::addQuad(scene, "plate", {-0.5f, 0.5f, -3.0f}, {0.5f, 0.5f, -3.0f}, {0.5f, 1.5f, -3.0f}, {-0.5f, 1.5f, -3.0f});
  scene.light = {2.0f, 20.0f, 5.0f, 1.0f};
  scene.camera.position = {0.0f, 1.0f, 0.0f};
  scene.camera.direction = {0.0f, -0.1f, -1.0f};
  scene.camera.up = {0.0f, 1.0f, 0.0f};
  scene.camera.fovYDegrees = 60.0f;
  return scene;
}

uint64_t platePixels(const GBuffer& g) {
  uint64_t n = 0;
  for (const uint32_t t : g.triangle) n += t == 2 || t == 3;
  return n;
}

TEST(GpuNearPlane, NearGeometryIsNotClipped) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = hugeGroundAndNearPlate();
  const EmbreeScene embree(scene);
  const ExactReferee referee(scene);
  const GBuffer exact = traceGBuffer(embree, scene, scene.camera, kWidth, kHeight);
  ASSERT_GT(platePixels(exact), 200u);
  for (const char* method : {"cssv", "tssv-triangle-two-pass", "rt"}) {
    const gpu::Rendering r = renderer.render(scene, kWidth, kHeight, test::singleFrame(method, true));
    // The plate's outline may fall either way at its edges (rasterization against exact rays).
    const uint64_t gpu = platePixels(r.gbuffer), reference = platePixels(exact);
    EXPECT_LE(gpu > reference ? gpu - reference : reference - gpu, 40u) << method;
    uint64_t sameTriangle = 0;
    for (size_t i = 0; i < exact.triangle.size(); ++i) sameTriangle += exact.triangle[i] == r.gbuffer.triangle[i];
    EXPECT_GT(sameTriangle, exact.triangle.size() - 60) << method;
    const ReferenceComparison m = compareWithReference(referee, scene.camera, scene.light, r.gbuffer, r.masks.front());
    EXPECT_TRUE(m.elsewhere.empty()) << method << ": " << m.elsewhere.size() << " pixels wrong";
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuNearPlane, CameraTouchingTheGroundIsAnError) {
  gpu::Renderer& renderer = test::validatedRenderer();
  Scene scene = hugeGroundAndNearPlate();
  scene.camera.position = {0.0f, 0.0f, 0.0f};
  scene.camera.direction = {0.0f, 0.3f, -1.0f};
  try {
    renderer.render(scene, kWidth, kHeight, test::singleFrame("cssv"));
    ADD_FAILURE() << "a camera on the ground rendered";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), gpu::input::kCamera);
    EXPECT_NE(std::string(e.what()).find("touches the scene's geometry"), std::string::npos) << e.what();
  }
  // 1e-30 above the ground is touching it: the ground's coordinates (5e4) resolve no such distance.
  scene.camera.position = {0.0f, 1e-30f, 0.0f};
  EXPECT_THROW(renderer.render(scene, kWidth, kHeight, test::singleFrame("cssv")), InputError);
  // A distance that tiny coordinates resolve (3e-27 above a triangle 1e-26 across), but so close
  // that the far ground's depth would fall out of float's normal range.
  Scene tiny = hugeGroundAndNearPlate();
  for (glm::vec3& p : tiny.positions) p.y -= 1.0f;
  test::addQuad(tiny, "speck", {-1e-26f, 0, -1e-26f}, {1e-26f, 0, -1e-26f}, {1e-26f, 0, 1e-26f}, {-1e-26f, 0, 1e-26f});
  tiny.camera.position = {0.0f, 3e-27f, 0.0f};
  try {
    renderer.render(tiny, kWidth, kHeight, test::singleFrame("cssv"));
    ADD_FAILURE() << "a camera 3e-27 from a triangle, 5e4 from the farthest, rendered";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), gpu::input::kCamera);
    EXPECT_NE(std::string(e.what()).find("too close"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sombra
