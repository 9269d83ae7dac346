// volumeOverlapBound: the CPU cost a stencil method pays once per new light to choose its counter.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "sombra/scene/load.hpp"
#include "sombra/shadow_volume/overlap_bound.hpp"

namespace {

const sombra::Scene* cachedScene(const std::string& spec) {
  static std::map<std::string, std::unique_ptr<sombra::Scene>> cache;
  auto& slot = cache[spec];
  if (!slot) slot = std::make_unique<sombra::Scene>(sombra::loadScene(spec));
  return slot.get();
}

void overlapBound(benchmark::State& state, const std::string& spec, bool directional) {
  const sombra::Scene* scene = cachedScene(spec);
  const glm::vec4 light = directional ? glm::vec4(0.3f, 1.0f, 0.2f, 0.0f) : scene->light;
  uint32_t bound = 0;
  for (auto _ : state) {
    bound = sombra::volumeOverlapBound(scene->positions, scene->triangles, light);
    benchmark::DoNotOptimize(bound);
  }
  state.counters["triangles"] = static_cast<double>(scene->triangles.size());
  state.counters["bound"] = bound;
  state.counters["triangles/s"] =
      benchmark::Counter(static_cast<double>(scene->triangles.size()), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK_CAPTURE(overlapBound, default_point, std::string("default"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(overlapBound, spheres_70x70_point, std::string("spheres:70x70"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(overlapBound, spheres_70x70_directional, std::string("spheres:70x70"), true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(overlapBound, hairball_5000_point, std::string("hairball:5000"), false)->Unit(benchmark::kMillisecond);

}  // namespace
