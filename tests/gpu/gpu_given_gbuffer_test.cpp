// Masks for the caller's own G-buffer (Session::render(view, gbuffer)): the sample-testing methods
// shade the given samples exactly, even ones another camera saw (but for the pixels they doubt,
// re-decided for the view's own rays); the stencil methods keep the depth they rasterize; bad
// G-buffers are refused.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/reference/reference_comparison.hpp"
#include "sombra/scene/load.hpp"

namespace sombra {
namespace {

constexpr uint32_t kSize = 128;

// The exactness suite's bar: nothing wrong away from a shadow boundary, few pixels next to one.
void expectExact(const ExactReferee& referee, const Scene& scene, const Camera& camera, const GBuffer& g,
                 const std::vector<uint8_t>& mask) {
  const ReferenceComparison m = compareWithReference(referee, camera, scene.light, g, mask);
  std::printf("%llu compared, %llu differ, %llu elsewhere\n", (unsigned long long)m.comparedPixels,
              (unsigned long long)m.mask.differing, (unsigned long long)m.elsewhere.size());
  EXPECT_GT(m.comparedPixels, 1000u);
  EXPECT_TRUE(m.elsewhere.empty()) << "first at pixel " << (m.elsewhere.empty() ? 0 : m.elsewhere[0]);
  EXPECT_LT(double(m.mask.differingNearBoundary + m.differingBoundaryInPixel - m.differingOffOwnTriangle),
            0.001 * double(m.mask.pixels));
}

TEST(GpuGivenGBuffer, SampleMethodsShadeTheGivenSamples) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("default");
  const EmbreeScene embree(scene);
  const ExactReferee referee(scene);
  // Embree's G-buffer of another camera than the session renders: only the given samples can
  // give the reference's mask of that camera.
  Camera other = scene.camera;
  other.position += glm::vec3(3.0f, 2.0f, -2.0f);
  other.direction = scene.bounds().center() - other.position;
  const GBuffer given = traceGBuffer(embree, scene, other, kSize, kSize);
  // A pixel the method doubts is re-decided for view.camera's ray on its given triangle
  // (Session::render's contract), so it may hold that sample's bit instead of the other camera's.
  const std::vector<uint8_t> ownRays =
      referee.decideImage(scene.camera, kSize, kSize, scene.light, given.triangle).mask;
  const std::vector<uint8_t> otherRays = referee.decideImage(other, kSize, kSize, scene.light, given.triangle).mask;
  for (const std::string method : {"rt", "ptsv", "cptsv", "dpsv", "ofts", "dpm", "cube"}) {
    SCOPED_TRACE(method);
    gpu::Session session = renderer.open(scene, kSize, kSize, test::singleFrame(method));
    const gpu::Rendering own = session.render(gpu::FrameView{scene.camera, {scene.light}});
    const gpu::Rendering r = session.render(gpu::FrameView{scene.camera, {scene.light}}, given);
    EXPECT_EQ(r.gbuffer.triangle, given.triangle);
    EXPECT_EQ(r.gbuffer.position, given.position);
    EXPECT_NE(r.masks.front(), own.masks.front());
    if (gpu::findMethod(method).precise) {
      std::vector<uint8_t> mask = r.masks.front();
      uint64_t redecidedThere = 0;
      for (size_t i = 0; i < mask.size(); ++i)
        if (mask[i] != otherRays[i] && mask[i] == ownRays[i]) {
          mask[i] = otherRays[i];
          ++redecidedThere;
        }
      EXPECT_LE(redecidedThere, r.redecidedPixels.at(0));
      expectExact(referee, scene, other, given, mask);
    }
    // The next frame without it is the session's own G-buffer again.
    EXPECT_EQ(session.render(gpu::FrameView{scene.camera, {scene.light}}).masks, own.masks);
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuGivenGBuffer, StencilMethodsKeepTheirDepth) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("default");
  const EmbreeScene embree(scene);
  const ExactReferee referee(scene);
  const GBuffer given = traceGBuffer(embree, scene, scene.camera, kSize, kSize);
  gpu::Session session = renderer.open(scene, kSize, kSize, test::singleFrame("cssv"));
  const gpu::Rendering own = session.render(gpu::FrameView{scene.camera, {scene.light}});
  const gpu::Rendering r = session.render(gpu::FrameView{scene.camera, {scene.light}}, given);
  EXPECT_EQ(r.masks, own.masks);
  EXPECT_EQ(r.gbuffer.triangle, given.triangle);
  expectExact(referee, scene, scene.camera, given, r.masks.front());
  test::expectNoValidationErrors(renderer);
}

TEST(GpuGivenGBuffer, RefusesBadGBuffers) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("default");
  const GBuffer given = traceGBuffer(EmbreeScene(scene), scene, scene.camera, kSize, kSize);
  gpu::Session session = renderer.open(scene, kSize, kSize, test::singleFrame("rt"));
  const gpu::FrameView view{scene.camera, {scene.light}};
  GBuffer small = traceGBuffer(EmbreeScene(scene), scene, scene.camera, kSize / 2, kSize);
  EXPECT_THROW(session.render(view, small), std::invalid_argument);
  GBuffer badTriangle = given;
  badTriangle.triangle[kSize * kSize / 2] = uint32_t(scene.triangles.size());
  EXPECT_THROW(session.render(view, badTriangle), std::invalid_argument);
  GBuffer notFinite = given;
  notFinite.triangle[0] = 0;
  notFinite.position[0].x = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(session.render(view, notFinite), std::invalid_argument);
}

}  // namespace
}  // namespace sombra
