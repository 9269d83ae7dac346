// Loading the real scenes through sombra's own readers (auto) and through Assimp, side by side;
// Assimp without the watchdog's child process, so both measure the parse alone.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "sombra/scene/import.hpp"

namespace {

void importFile(benchmark::State& state, const std::string& path, sombra::Importer importer) {
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("missing " + path).c_str());
    return;
  }
  const sombra::ImportOptions options{importer, 0.0};
  size_t triangles = 0;
  for (auto _ : state) {
    const sombra::Scene scene = sombra::importScene(path, options);
    triangles = scene.triangles.size();
    benchmark::DoNotOptimize(scene.positions.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["MB/s"] = benchmark::Counter(static_cast<double>(std::filesystem::file_size(path)) / 1e6,
                                              benchmark::Counter::kIsIterationInvariantRate);
}

const std::string kScenes = SOMBRA_SCENES_DIR;
constexpr auto kAuto = sombra::Importer::Automatic;
constexpr auto kAssimp = sombra::Importer::Assimp;

BENCHMARK_CAPTURE(importFile, dragon_ply_auto, kScenes + "/stanford-dragon/dragon_vrip.ply", kAuto)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(importFile, dragon_ply_assimp, kScenes + "/stanford-dragon/dragon_vrip.ply", kAssimp)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(importFile, conference_obj_auto, kScenes + "/conference/conference.obj", kAuto)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(importFile, conference_obj_assimp, kScenes + "/conference/conference.obj", kAssimp)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(importFile, sponza_obj_auto, kScenes + "/sponza-dabrovic/sponza.obj", kAuto)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(importFile, sponza_obj_assimp, kScenes + "/sponza-dabrovic/sponza.obj", kAssimp)
    ->Unit(benchmark::kMillisecond);

}  // namespace
