// Silhouette extraction throughput per algorithm and kernel, on grids of spheres from cache-sized
// to far beyond the caches and on the full Stanford dragon, compared with the machine's streaming
// memory bandwidth (measured here: 2 threads summing a 1 GiB float array).
//   edges/s           unique edges processed per second
//   bytes/s           kernel input (kernelBytesRead) per second
//   bandwidth_ratio   bytes/s over the measured bandwidth
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "sombra/scene/load.hpp"
#include "sombra/silhouette/analyze.hpp"
#include "sombra/silhouette/extractor.hpp"

namespace {

using namespace sombra;

float sumRange(const float* p, size_t n) {
  // Independent partial sums so that the loop vectorizes without reassociating one sum.
  float partial[16] = {};
  for (size_t i = 0; i + 16 <= n; i += 16)
    for (int j = 0; j < 16; ++j) partial[j] += p[i + j];
  float s = 0.0f;
  for (const float v : partial) s += v;
  return s;
}

// Best of 10 passes of 2 threads each summing half of a 1 GiB array; bytes per second.
double streamingBandwidth() {
  static const double bandwidth = [] {
    const size_t n = size_t{1} << 28;
    std::vector<float> data(n, 1.0f);
    double best = 0.0;
    for (int pass = 0; pass < 10; ++pass) {
      float sums[2] = {};
      const auto start = std::chrono::steady_clock::now();
      std::thread other([&] { sums[1] = sumRange(data.data() + n / 2, n / 2); });
      sums[0] = sumRange(data.data(), n / 2);
      other.join();
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      benchmark::DoNotOptimize(sums);
      best = std::max(best, n * sizeof(float) / seconds);
    }
    return best;
  }();
  return bandwidth;
}

void BM_MemoryBandwidth(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(streamingBandwidth());
  state.counters["bytes/s"] = streamingBandwidth();
}
BENCHMARK(BM_MemoryBandwidth)->Iterations(1);

struct Prepared {
  Scene scene;
  EdgeAdjacency adjacency;
  std::unique_ptr<SilhouetteExtractor> extractor;
};

// Scenes are loaded once and kept for all benchmarks that use them.
Prepared* prepare(const std::string& spec) {
  static std::map<std::string, std::unique_ptr<Prepared>> cache;
  auto& slot = cache[spec];
  if (!slot) {
    slot = std::make_unique<Prepared>();
    slot->scene = loadScene(spec);
    slot->adjacency = buildAdjacency(slot->scene);
    slot->extractor = std::make_unique<SilhouetteExtractor>(slot->adjacency);
  }
  return slot.get();
}

void BM_Silhouette(benchmark::State& state, const std::string& spec, MultiplicityAlgorithm algorithm,
                   SilhouetteKernel kernel) {
  if (!std::filesystem::exists(spec) && spec.find(':') == std::string::npos) {
    state.SkipWithError((spec + " not found").c_str());
    return;
  }
  Prepared* p = prepare(spec);
  if (algorithm == MultiplicityAlgorithm::ReferenceEdge) p->extractor->planes();
  const double bandwidth = streamingBandwidth();
  size_t silhouette = 0;
  for (auto _ : state) {
    const Silhouette& s = p->extractor->extract(p->scene.light, algorithm, kernel);
    silhouette = s.encoded.size();
    benchmark::DoNotOptimize(s.encoded.data());
  }
  const double iterations = static_cast<double>(state.iterations());
  const double bytes = static_cast<double>(kernelBytesRead(p->adjacency, algorithm));
  state.counters["edges/s"] = benchmark::Counter(p->adjacency.edgeCount() * iterations, benchmark::Counter::kIsRate);
  state.counters["bytes/s"] = benchmark::Counter(bytes * iterations, benchmark::Counter::kIsRate);
  state.counters["bandwidth_ratio"] = benchmark::Counter(bytes * iterations / bandwidth, benchmark::Counter::kIsRate);
  state.counters["edges"] = static_cast<double>(p->adjacency.edgeCount());
  state.counters["silhouette"] = static_cast<double>(silhouette);
}

const std::string kDragon = std::string(SOMBRA_SCENES_DIR) + "/stanford-dragon/dragon_vrip.ply";

void registerAll() {
  const std::pair<std::string, std::string> scenes[] = {{"spheres:8x8", "spheres:8x8"},
                                                        {"spheres:32x32", "spheres:32x32"},
                                                        {"spheres:64x64", "spheres:64x64"},
                                                        {"dragon", kDragon}};
  const std::pair<const char*, SilhouetteKernel> kernels[] = {
      {"scalar", SilhouetteKernel::Scalar}, {"simd", SilhouetteKernel::Simd}, {"threads", SilhouetteKernel::Threads}};
  for (const auto& [label, spec] : scenes) {
    for (const auto& [name, kernel] : kernels)
      benchmark::RegisterBenchmark(("reference-edge/" + std::string(name) + "/" + label).c_str(), BM_Silhouette, spec,
                                   MultiplicityAlgorithm::ReferenceEdge, kernel)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    if (label == "spheres:32x32" || label == "dragon")
      for (const auto algorithm : {MultiplicityAlgorithm::Naive, MultiplicityAlgorithm::Robust3})
        benchmark::RegisterBenchmark((std::string(toString(algorithm)) + "/scalar/" + label).c_str(), BM_Silhouette,
                                     spec, algorithm, SilhouetteKernel::Scalar)
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
  }
}

const int registered = (registerAll(), 0);

}  // namespace
