// rt-cpu in real time (issue 32): at 1920x1080, for Sponza's interior view, the dragon and the
// Conference room, every stage of a CPU frame by each variant, best of 3 (the `min` rows):
//   bvh_build/<embree|tiles>                the scene's acceleration structure, built once
//   gbuffer/<embree_packets|tiles>          primary visibility (Embree's 16-ray packets; the tile
//                                           tracer, storage reused from frame to frame)
//   shadow/<embree_single|embree_packets|embree_exact|tiles>
//                                           the mask: Embree's plain rtcOccluded1 loop, its 16-ray
//                                           packets (both with tolerances), the packets with the
//                                           referee deciding what the tolerances did
//                                           (exactShadowMask), the tile tracer (exact)
//   shading                                 shadeGBuffer into a reused image
//   frame/<embree|tiles>                    G-buffer + shadow + shading (the tiles: traceFrame(),
//                                           each tile's shadow rays right after its G-buffer)
// Counter `rays`: the rays one call traces (shadow rays: the surface samples; primary rays: the
// pixels), from which bench/cpu_realtime.sh, which runs this and prints the table, derives
// rays/s and each shadow figure's speed over the rtcOccluded1 loop's in the same run.
#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "sombra/image/shading.hpp"
#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/exact_shadow_mask.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/reference/scene_shading.hpp"
#include "sombra/reference/shadow_tracer.hpp"
#include "sombra/reference/tile_tracer.hpp"
#include "sombra/scene/load.hpp"

namespace {

constexpr uint32_t kWidth = 1920;
constexpr uint32_t kHeight = 1080;

struct View {
  std::string file;
  bool ownView = false;  // use the camera and light below rather than the scene's defaults
  sombra::Camera camera;
  glm::vec4 light{0.0f};
};

View sponza() {
  View v{SOMBRA_SCENES_DIR "/sponza-dabrovic/sponza.obj", true, {}, {0.0f, 12.0f, 0.0f, 1.0f}};
  v.camera.position = {-14.0f, 3.0f, 0.0f};
  v.camera.direction = {1.0f, 0.15f, 0.0f};
  v.camera.fovYDegrees = 70.0f;
  return v;
}

View dragon() { return {SOMBRA_SCENES_DIR "/stanford-dragon/dragon_vrip.ply", false, {}, {}}; }

View conference() {
  // The first key of bench/suites/paths/conference.keys and the suites' light.
  View v{SOMBRA_SCENES_DIR "/conference/conference.obj", true, {}, {330.0f, 560.0f, -190.0f, 1.0f}};
  v.camera.position = {-800.0f, 250.0f, -200.0f};
  v.camera.direction = {1.0f, -0.2f, 0.0f};
  v.camera.fovYDegrees = 70.0f;
  return v;
}

// A scene with both tracers built and one frame of each already rendered, so that the measured
// frames reuse their storage as the viewer's do.
struct Prepared {
  sombra::Scene scene;
  std::unique_ptr<sombra::EmbreeScene> embree;
  std::unique_ptr<sombra::TileTracer> tiles;
  std::unique_ptr<sombra::ExactReferee> referee;
  std::vector<glm::vec3> colors;
  sombra::GBuffer gbuffer;  // the tile tracer's, for the shadow and shading figures
  std::vector<uint8_t> mask;
  sombra::Image image;
  // What the measured frames write into, allocated by the first one.
  sombra::GBuffer frameGBuffer;
  std::vector<uint8_t> frameMask;
  sombra::Image frameImage;
  uint64_t shadowRays = 0;
};

Prepared& prepare(const std::string& name) {
  static std::map<std::string, Prepared> cache;
  auto found = cache.find(name);
  if (found != cache.end()) return found->second;
  const View view = name == "sponza" ? sponza() : name == "dragon" ? dragon() : conference();
  Prepared p;
  p.scene = sombra::loadScene(view.file);
  if (view.ownView) {
    p.scene.camera = view.camera;
    p.scene.light = view.light;
  }
  p.embree = std::make_unique<sombra::EmbreeScene>(p.scene);
  p.tiles = std::make_unique<sombra::TileTracer>(p.scene);
  p.referee = std::make_unique<sombra::ExactReferee>(p.scene);
  p.colors = sombra::triangleBaseColors(p.scene);
  p.tiles->traceGBuffer(p.scene.camera, kWidth, kHeight, p.gbuffer);
  sombra::TileShadowStats stats;
  p.tiles->traceShadowMask(p.gbuffer, p.scene.camera, p.scene.light, p.mask, &stats);
  p.shadowRays = stats.rays;
  sombra::shadeGBuffer(p.gbuffer, {&p.mask}, p.colors, {p.scene.light}, p.image);
  p.frameGBuffer = p.gbuffer;
  p.frameMask = p.mask;
  p.frameImage = p.image;
  return cache.emplace(name, std::move(p)).first->second;
}

void setRays(benchmark::State& state, double rays) { state.counters["rays"] = rays; }

void bvhEmbree(benchmark::State& state, const std::string& name) {
  Prepared& p = prepare(name);
  for (auto _ : state) benchmark::DoNotOptimize(sombra::EmbreeScene(p.scene).handle());
}

void bvhTiles(benchmark::State& state, const std::string& name) {
  Prepared& p = prepare(name);
  for (auto _ : state) benchmark::DoNotOptimize(sombra::TileTracer(p.scene).buildSeconds());
}

void gbufferEmbree(benchmark::State& state, const std::string& name) {
  Prepared& p = prepare(name);
  for (auto _ : state)
    benchmark::DoNotOptimize(sombra::traceGBuffer(*p.embree, p.scene, p.scene.camera, kWidth, kHeight).triangle.data());
  setRays(state, double(kWidth) * kHeight);
}

void gbufferTiles(benchmark::State& state, const std::string& name) {
  Prepared& p = prepare(name);
  for (auto _ : state) {
    p.tiles->traceGBuffer(p.scene.camera, kWidth, kHeight, p.frameGBuffer);
    benchmark::DoNotOptimize(p.frameGBuffer.triangle.data());
  }
  setRays(state, double(kWidth) * kHeight);
}

void shadowEmbree(benchmark::State& state, const std::string& name, bool single) {
  Prepared& p = prepare(name);
  sombra::ShadowTraceOptions options;
  options.oneRayAtATime = single;
  for (auto _ : state)
    benchmark::DoNotOptimize(sombra::traceShadowMask(*p.embree, p.gbuffer, p.scene.light, nullptr, options).data());
  setRays(state, double(p.shadowRays));
}

void shadowEmbreeExact(benchmark::State& state, const std::string& name) {
  Prepared& p = prepare(name);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        sombra::exactShadowMask(*p.embree, *p.referee, p.scene.camera, p.gbuffer, p.scene.light).mask.data());
  setRays(state, double(p.shadowRays));
}

void shadowTiles(benchmark::State& state, const std::string& name) {
  Prepared& p = prepare(name);
  sombra::TileShadowStats stats;
  for (auto _ : state) {
    p.tiles->traceShadowMask(p.gbuffer, p.scene.camera, p.scene.light, p.frameMask, &stats);
    benchmark::DoNotOptimize(p.frameMask.data());
  }
  setRays(state, double(p.shadowRays));
  state.counters["undecided"] = double(stats.undecided);
  const double tiles = double(std::max<uint64_t>(stats.tiles, 1));
  state.counters["nodes_per_tile"] = double(stats.nodes) / tiles;
  state.counters["leaves_per_tile"] = double(stats.leaves) / tiles;
}

void shading(benchmark::State& state, const std::string& name) {
  Prepared& p = prepare(name);
  for (auto _ : state) {
    sombra::shadeGBuffer(p.gbuffer, {&p.mask}, p.colors, {p.scene.light}, p.frameImage);
    benchmark::DoNotOptimize(p.frameImage.pixels.data());
  }
}

void frameEmbree(benchmark::State& state, const std::string& name) {
  Prepared& p = prepare(name);
  for (auto _ : state) {
    const sombra::GBuffer g = sombra::traceGBuffer(*p.embree, p.scene, p.scene.camera, kWidth, kHeight);
    const std::vector<uint8_t> mask = sombra::traceShadowMask(*p.embree, g, p.scene.light);
    benchmark::DoNotOptimize(sombra::shadeGBuffer(g, mask, p.colors, p.scene.light).pixels.data());
  }
}

void frameTiles(benchmark::State& state, const std::string& name) {
  Prepared& p = prepare(name);
  for (auto _ : state) {
    p.tiles->traceFrame(p.scene.camera, kWidth, kHeight, p.scene.light, p.frameGBuffer, p.frameMask);
    sombra::shadeGBuffer(p.frameGBuffer, {&p.frameMask}, p.colors, {p.scene.light}, p.frameImage);
    benchmark::DoNotOptimize(p.frameImage.pixels.data());
  }
}

double smallest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

void registerScene(const std::string& name) {
  const auto add = [&](const std::string& figure, auto function, auto... extra) {
    benchmark::RegisterBenchmark((name + "/" + figure).c_str(), function, name, extra...)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MeasureProcessCPUTime()
        ->Iterations(1)
        ->Repetitions(3)
        ->ComputeStatistics("min", smallest)
        ->ReportAggregatesOnly(true);
  };
  add("bvh_build/embree", bvhEmbree);
  add("bvh_build/tiles", bvhTiles);
  add("gbuffer/embree_packets", gbufferEmbree);
  add("gbuffer/tiles", gbufferTiles);
  add("shadow/embree_single", shadowEmbree, true);
  add("shadow/embree_packets", shadowEmbree, false);
  add("shadow/embree_exact", shadowEmbreeExact);
  add("shadow/tiles", shadowTiles);
  add("shading", shading);
  add("frame/embree", frameEmbree);
  add("frame/tiles", frameTiles);
}

}  // namespace

int main(int argc, char** argv) {
  for (const char* scene : {"sponza", "dragon", "conference"}) registerScene(scene);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
