// Exact CPU reference at 1920x1080: primary G-buffer and shadow rays per second (target: 25 M
// shadow rays/s on 2 cores), on spheres:8x8 and the Stanford dragon, with their default views;
// and the exact referee's masks of the same G-buffers (goal: under 3 times the shadow rays' time).
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "sombra/reference/embree_scene.hpp"
#include "sombra/reference/exact_referee.hpp"
#include "sombra/reference/gbuffer.hpp"
#include "sombra/reference/shadow_tracer.hpp"
#include "sombra/scene/load.hpp"

namespace {

constexpr uint32_t kWidth = 1920;
constexpr uint32_t kHeight = 1080;

struct Prepared {
  sombra::Scene scene;
  std::unique_ptr<sombra::EmbreeScene> embree;
  sombra::GBuffer gbuffer;
  std::unique_ptr<sombra::ExactReferee> referee;  // its candidate BVH built
};

// Loading and the BVH build are not what is measured; each scene is prepared once.
const Prepared& prepare(const std::string& spec) {
  static std::map<std::string, Prepared> cache;
  auto found = cache.find(spec);
  if (found == cache.end()) {
    Prepared p;
    p.scene = sombra::loadScene(spec);
    p.embree = std::make_unique<sombra::EmbreeScene>(p.scene);
    p.gbuffer = sombra::traceGBuffer(*p.embree, p.scene, p.scene.camera, kWidth, kHeight);
    p.referee = std::make_unique<sombra::ExactReferee>(p.scene);
    p.referee->decidePixels(p.scene.camera, kWidth, kHeight, p.scene.light, p.gbuffer.triangle, {0});
    found = cache.emplace(spec, std::move(p)).first;
  }
  return found->second;
}

void shadowRays(benchmark::State& state, const std::string& spec) {
  const Prepared& p = prepare(spec);
  uint64_t rays = 0;
  for (auto _ : state) {
    sombra::ShadowTraceStats stats;
    benchmark::DoNotOptimize(sombra::traceShadowMask(*p.embree, p.gbuffer, p.scene.light, &stats));
    rays += stats.rays;
  }
  state.counters["rays/s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
  state.counters["triangles"] = double(p.scene.triangles.size());
}

void refereeMask(benchmark::State& state, const std::string& spec) {
  const Prepared& p = prepare(spec);
  uint64_t samples = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.referee->decideImage(p.scene.camera, kWidth, kHeight, p.scene.light, p.gbuffer.triangle));
    samples += uint64_t(kWidth) * kHeight;
  }
  state.counters["samples/s"] = benchmark::Counter(double(samples), benchmark::Counter::kIsRate);
  state.counters["triangles"] = double(p.scene.triangles.size());
}

void gbufferRays(benchmark::State& state, const std::string& spec) {
  const Prepared& p = prepare(spec);
  uint64_t rays = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sombra::traceGBuffer(*p.embree, p.scene, p.scene.camera, kWidth, kHeight));
    rays += uint64_t(kWidth) * kHeight;
  }
  state.counters["rays/s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
}

const std::string kDragon = SOMBRA_SCENES_DIR "/stanford-dragon/dragon_vrip.ply";

}  // namespace

// Tracing runs on TBB's threads: rates are per wall-clock second, and the CPU column is the
// whole process's, so that rays per CPU-second can be told apart from a busy machine.
BENCHMARK_CAPTURE(shadowRays, spheres_8x8, std::string("spheres:8x8"))
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(shadowRays, dragon, kDragon)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(refereeMask, spheres_8x8, std::string("spheres:8x8"))
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(refereeMask, dragon, kDragon)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(gbufferRays, spheres_8x8, std::string("spheres:8x8"))
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_CAPTURE(gbufferRays, dragon, kDragon)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
