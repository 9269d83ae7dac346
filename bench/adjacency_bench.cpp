// Edge adjacency build (weld + unique edges + planes + instances) on procedural and real scenes.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>

#include "sombra/scene/load.hpp"
#include "sombra/topology/adjacency.hpp"

namespace {

const sombra::Scene* cachedScene(const std::string& spec) {
  static std::map<std::string, std::unique_ptr<sombra::Scene>> cache;
  auto& slot = cache[spec];
  if (!slot) slot = std::make_unique<sombra::Scene>(sombra::loadScene(spec));
  return slot.get();
}

void buildAdjacency(benchmark::State& state, const std::string& spec) {
  if (spec.find('/') != std::string::npos && !std::filesystem::exists(spec)) {
    state.SkipWithError(("missing " + spec).c_str());
    return;
  }
  const sombra::Scene* scene = cachedScene(spec);
  size_t edges = 0;
  for (auto _ : state) {
    const sombra::EdgeAdjacency adjacency = sombra::buildAdjacency(*scene);
    edges = adjacency.edgeCount();
    benchmark::DoNotOptimize(adjacency.edgeA.data());
  }
  state.counters["triangles"] = static_cast<double>(scene->triangles.size());
  state.counters["edges"] = static_cast<double>(edges);
  state.counters["triangles/s"] =
      benchmark::Counter(static_cast<double>(scene->triangles.size()), benchmark::Counter::kIsIterationInvariantRate);
}

const std::string kScenes = SOMBRA_SCENES_DIR;

BENCHMARK_CAPTURE(buildAdjacency, spheres_8x8, std::string("spheres:8x8"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(buildAdjacency, spheres_32x32, std::string("spheres:32x32"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(buildAdjacency, sponza, kScenes + "/sponza-dabrovic/sponza.obj")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(buildAdjacency, conference, kScenes + "/conference/conference.obj")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(buildAdjacency, dragon, kScenes + "/stanford-dragon/dragon_vrip.ply")->Unit(benchmark::kMillisecond);

}  // namespace
