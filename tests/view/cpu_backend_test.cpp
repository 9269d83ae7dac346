// rt-cpu's ShadowBackend (apps/sombra/backend): a frame rendered into the storage of a recycled
// one, after a resize and with another number of lights, equals the same frame from a fresh
// backend, and its masks are the tile tracer's; the viewer's one-pass frames are the staged ones.
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shadow_backend.hpp"
#include "sombra/gpu/method_options.hpp"
#include "sombra/gpu/stages.hpp"
#include "sombra/reference/tile_tracer.hpp"
#include "sombra/scene/procedural.hpp"

namespace sombra::cli {
namespace {

std::set<std::string> stagesBut(const gpu::Rendering& r, const std::string& left) {
  std::set<std::string> stages;
  for (const auto& [stage, ms] : r.stageMs)
    if (stage != left) stages.insert(stage);
  return stages;
}

TEST(CpuBackend, RecycledStorageGivesTheFreshFrame) {
  const Scene scene = makeProceduralScene("default");
  gpu::MethodOptions options;
  options.method = gpu::Method::RtCpu;
  const auto tiles = std::make_shared<const TileTracer>(scene);

  Camera first = scene.camera;
  first.position += glm::vec3(0.5f, 0.25f, 0.0f);
  const gpu::FrameView before{first, {scene.light, scene.light + glm::vec4(1.0f, 0.5f, 0.0f, 0.0f)}};
  const gpu::FrameView after{scene.camera, {scene.light}};

  std::unique_ptr<ShadowBackend> recycled = openShadowBackend(nullptr, scene, 96, 64, options, tiles);
  recycled->recycle(recycled->render(before));
  recycled->resize(64, 48);
  const gpu::Rendering r = recycled->render(after);

  std::unique_ptr<ShadowBackend> fresh = openShadowBackend(nullptr, scene, 64, 48, options, tiles);
  const gpu::Rendering f = fresh->render(after);

  ASSERT_EQ(r.gbuffer.width, 64u);
  ASSERT_EQ(r.gbuffer.height, 48u);
  EXPECT_EQ(r.gbuffer.triangle, f.gbuffer.triangle);
  EXPECT_EQ(r.gbuffer.position, f.gbuffer.position);
  EXPECT_EQ(r.gbuffer.normal, f.gbuffer.normal);
  ASSERT_EQ(r.masks.size(), 1u);
  EXPECT_EQ(r.masks, f.masks);
  EXPECT_EQ(r.redecidedPixels, f.redecidedPixels);
  EXPECT_EQ(r.shaded.width, 64u);
  EXPECT_EQ(r.shaded.pixels, f.shaded.pixels);
  // The fresh backend's first frame adds the BVH build; no stage of the two-light frame stays.
  EXPECT_EQ(r.stageMs.count(gpu::stage::kBvhBuild), 0u);
  EXPECT_EQ(f.stageMs.count(gpu::stage::kBvhBuild), 1u);
  EXPECT_EQ(stagesBut(r, gpu::stage::kBvhBuild), stagesBut(f, gpu::stage::kBvhBuild));

  std::vector<uint8_t> mask;
  tiles->traceShadowMask(f.gbuffer, scene.camera, scene.light, mask);
  EXPECT_EQ(f.masks.front(), mask);
  size_t shadowed = 0;
  for (const uint8_t bit : mask) shadowed += bit == 0;
  EXPECT_GT(shadowed, 0u);  // the default scene's view holds a shadow, so the masks compare something
}

// The viewer's one-pass frames (traceFrame() for the first light) give the staged frames' bits,
// for each of two lights, and time the frame as a whole.
TEST(CpuBackend, OnePassFrameGivesTheStagedFrame) {
  const Scene scene = makeProceduralScene("default");
  gpu::MethodOptions options;
  options.method = gpu::Method::RtCpu;
  const auto tiles = std::make_shared<const TileTracer>(scene);
  const gpu::FrameView view{scene.camera, {scene.light, scene.light + glm::vec4(1.0f, 0.5f, 0.0f, 0.0f)}};

  const gpu::Rendering staged = openShadowBackend(nullptr, scene, 64, 48, options, tiles)->render(view);
  std::unique_ptr<ShadowBackend> backend = openShadowBackend(nullptr, scene, 64, 48, options, tiles, CpuFrame::OnePass);
  const gpu::Rendering first = backend->render(view);
  backend->recycle(first);
  const gpu::Rendering onePass = backend->render(view);

  EXPECT_EQ(onePass.gbuffer.triangle, staged.gbuffer.triangle);
  EXPECT_EQ(onePass.gbuffer.position, staged.gbuffer.position);
  EXPECT_EQ(onePass.gbuffer.normal, staged.gbuffer.normal);
  ASSERT_EQ(onePass.masks.size(), 2u);
  EXPECT_EQ(onePass.masks, staged.masks);
  EXPECT_NE(onePass.masks[0], onePass.masks[1]);  // the lights' masks differ, so their order is checked
  EXPECT_EQ(onePass.redecidedPixels, staged.redecidedPixels);
  EXPECT_EQ(onePass.shaded.pixels, staged.shaded.pixels);
  EXPECT_EQ(stagesBut(first, ""), (std::set<std::string>{gpu::stage::kBvhBuild, gpu::stage::kShading, gpu::stage::kTotal}));
  EXPECT_EQ(stagesBut(onePass, ""), (std::set<std::string>{gpu::stage::kShading, gpu::stage::kTotal}));
  EXPECT_GE(onePass.stageMs.at(gpu::stage::kTotal), onePass.stageMs.at(gpu::stage::kShading));
}

}  // namespace
}  // namespace sombra::cli
