// HSSV octree: build time, size and Table 7.1 traversal shares (Pot %, Sil %) per scene and depth,
// CPU traversal and the edge clusters' search against brute-force ReferenceEdge extraction over the
// same 1000 lights, and the outside hierarchy (build time, size, traversal) for 1000 lights outside
// the box or directional.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <random>

#include "sombra/octree/analyze.hpp"
#include "sombra/octree/build.hpp"
#include "sombra/octree/cluster_search.hpp"
#include "sombra/octree/traversal.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/silhouette/extractor.hpp"
#include "sombra/topology/adjacency.hpp"

namespace {

struct Prepared {
  sombra::Scene scene;
  sombra::EdgeAdjacency adjacency;
};

const Prepared* prepared(const std::string& spec) {
  static std::map<std::string, std::unique_ptr<Prepared>> cache;
  auto& slot = cache[spec];
  if (!slot) {
    slot = std::make_unique<Prepared>();
    slot->scene = sombra::loadScene(spec);
    slot->adjacency = sombra::buildAdjacency(slot->scene);
  }
  return slot.get();
}

sombra::OctreeParameters parameters(uint32_t depth,
                                    sombra::OctreeCompression compression = sombra::OctreeCompression::Bitmask8) {
  sombra::OctreeParameters p;
  p.depth = depth;
  p.scale = 1.0f;
  p.compression = compression;
  return p;
}

// A file that exists, or a procedural spec (which holds a ':').
bool present(benchmark::State& state, const std::string& path) {
  if (path.find(':') != std::string::npos || std::filesystem::exists(path)) return true;
  state.SkipWithError(("missing " + path).c_str());
  return false;
}

// One build per depth (Iterations(1)); the counters are Table 7.1's and Table 7.5's columns.
void octreeBuild(benchmark::State& state, const std::string& path, sombra::OctreeCompression compression) {
  if (!present(state, path)) return;
  const Prepared* p = prepared(path);
  const sombra::OctreeParameters params = parameters(static_cast<uint32_t>(state.range(0)), compression);
  std::unique_ptr<sombra::Octree> octree;
  for (auto _ : state)
    octree = std::make_unique<sombra::Octree>(sombra::buildOctree(p->adjacency, p->scene.bounds(), params));
  const sombra::OctreeAnalysis a = sombra::analyzeOctree(sombra::OctreeExtractor(*octree, p->adjacency));
  state.counters["edges"] = p->adjacency.edgeCount();
  state.counters["instances"] = p->adjacency.instanceCount();
  state.counters["size_MB"] = octree->bytes() / 1048576.0;
  state.counters["ids_M"] = octree->storedIds() / 1e6;
  state.counters["groups"] = static_cast<double>(octree->groups.size());
  state.counters["estimate_MB"] = sombra::estimateOctreeBytes(p->adjacency.edgeCount(), params) / 1048576.0;
  state.counters["pot_avg"] = a.potentialAverage;
  state.counters["sil_avg"] = a.silhouetteAverage;
  state.counters["pot_pct"] = a.potentialPercent;
  state.counters["sil_pct"] = a.silhouettePercent;
}

std::vector<glm::vec4> randomLights(const sombra::OctreeGeometry& geometry, uint32_t count) {
  std::mt19937 rng(1000);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const glm::dvec3 lo = geometry.rootMin(), hi = geometry.rootMax();
  std::vector<glm::vec4> lights;
  for (uint32_t i = 0; i < count; ++i)
    lights.emplace_back(glm::vec3(lo + glm::dvec3(unit(rng), unit(rng), unit(rng)) * (hi - lo) * 0.999), 1.0f);
  return lights;
}

struct TraversalFixture {
  const Prepared* scene;
  sombra::Octree octree;
  std::unique_ptr<sombra::OctreeExtractor> extractors[3][2];  // by SilhouetteKernel and TraversalOrder, on first use
  std::unique_ptr<sombra::SilhouetteExtractor> bruteForce;  // planes built once, as every frame would reuse them
  std::vector<glm::vec4> lights;

  const sombra::OctreeExtractor& extractor(sombra::SilhouetteKernel kernel, sombra::TraversalOrder order) {
    auto& e = extractors[static_cast<int>(kernel)][static_cast<int>(order)];
    if (!e) e = std::make_unique<sombra::OctreeExtractor>(octree, scene->adjacency, kernel, order);
    return *e;
  }
};

TraversalFixture* traversalFixture(const std::string& path, uint32_t depth) {
  static std::map<std::pair<std::string, uint32_t>, std::unique_ptr<TraversalFixture>> cache;
  auto& slot = cache[{path, depth}];
  if (!slot) {
    slot = std::make_unique<TraversalFixture>();
    slot->scene = prepared(path);
    slot->octree = sombra::buildOctree(slot->scene->adjacency, slot->scene->scene.bounds(), parameters(depth));
    slot->bruteForce = std::make_unique<sombra::SilhouetteExtractor>(slot->scene->adjacency);
    slot->bruteForce->planes();
    slot->lights = randomLights(slot->octree.geometry, 1000);
  }
  return slot.get();
}

// Groups on the light's path from its lowest voxel to the root that apply to it (PE and SE).
uint64_t pathGroups(const sombra::Octree& octree, const glm::vec4& light) {
  uint64_t node = *octree.geometry.lowestVoxel(glm::vec3(light)), groups = 0;
  uint32_t childBit = 0xFF;
  for (;;) {
    for (uint64_t g = octree.nodeFirstGroup[node]; g < octree.nodeFirstGroup[node + 1]; ++g)
      groups += (octree.groups[g].mask & childBit) != 0;
    if (node == 0) return groups;
    childBit = 1u << sombra::OctreeGeometry::childSlot(node);
    node = sombra::OctreeGeometry::parent(node);
  }
}

// One iteration = the silhouette for each of the 1000 lights, one after another.
void octreeTraversal(benchmark::State& state, const std::string& path, sombra::SilhouetteKernel kernel,
                     sombra::TraversalOrder order = sombra::TraversalOrder::Groups) {
  if (!present(state, path)) return;
  TraversalFixture* f = traversalFixture(path, static_cast<uint32_t>(state.range(0)));
  const sombra::OctreeExtractor& extractor = f->extractor(kernel, order);
  sombra::Silhouette out;  // reused, as brute force reuses its buffers
  size_t edges = 0;
  for (auto _ : state) {
    edges = 0;
    for (const glm::vec4& light : f->lights) {
      extractor.extract(light, out);
      edges += out.encoded.size();
    }
  }
  uint64_t groups = 0;
  for (const glm::vec4& light : f->lights) groups += pathGroups(f->octree, light);
  state.counters["groups_avg"] = static_cast<double>(groups) / f->lights.size();
  state.counters["silhouette_avg"] = static_cast<double>(edges) / f->lights.size();
  state.counters["lights/s"] = benchmark::Counter(static_cast<double>(f->lights.size()), benchmark::Counter::kIsIterationInvariantRate);
}

// The edge clusters' search of every light's silhouette, one iteration the lights one after
// another; counters: the clusters, the share their boxes skip, the search's memory.
void timeClusterSearch(benchmark::State& state, const std::string& path, const std::vector<glm::vec4>& lights) {
  static std::map<std::string, std::unique_ptr<sombra::ClusterExtractor>> cache;
  auto& extractor = cache[path];
  if (!extractor) extractor = std::make_unique<sombra::ClusterExtractor>(prepared(path)->adjacency);
  sombra::Silhouette out;
  size_t edges = 0, skipped = 0;
  for (auto _ : state) {
    edges = skipped = 0;
    for (const glm::vec4& light : lights) {
      sombra::ClusterCounts counts;
      extractor->extract(light, out, &counts);
      edges += out.encoded.size();
      skipped += counts.skipped;
    }
  }
  state.counters["clusters"] = extractor->clusterCount();
  state.counters["bounded"] = extractor->boundedClusters();
  state.counters["skipped_pct"] = 100.0 * skipped / lights.size() / std::max(extractor->boundedClusters(), 1u);
  state.counters["size_MB"] = extractor->bytes() / 1048576.0;
  state.counters["silhouette_avg"] = static_cast<double>(edges) / lights.size();
  state.counters["lights/s"] = benchmark::Counter(static_cast<double>(lights.size()), benchmark::Counter::kIsIterationInvariantRate);
}

// Over the traversal's 1000 lights (those of the octree of depth state.range(0), whose root box
// they fill), without building that octree.
void clusterSearch(benchmark::State& state, const std::string& path) {
  if (!present(state, path)) return;
  const Prepared* p = prepared(path);
  const sombra::OctreeParameters params = parameters(static_cast<uint32_t>(state.range(0)));
  timeClusterSearch(state, path, randomLights(sombra::OctreeGeometry(p->scene.bounds(), params.depth, params.scale), 1000));
}

// Brute-force extraction of every light's silhouette, the baseline the octree is measured against.
void timeBruteForce(benchmark::State& state, sombra::SilhouetteExtractor& extractor,
                    const std::vector<glm::vec4>& lights, sombra::SilhouetteKernel kernel) {
  size_t edges = 0;
  for (auto _ : state) {
    edges = 0;
    for (const glm::vec4& light : lights)
      edges += extractor.extract(light, sombra::MultiplicityAlgorithm::ReferenceEdge, kernel).encoded.size();
  }
  state.counters["silhouette_avg"] = static_cast<double>(edges) / lights.size();
}

void bruteForce(benchmark::State& state, const std::string& path, sombra::SilhouetteKernel kernel) {
  if (!present(state, path)) return;
  TraversalFixture* f = traversalFixture(path, static_cast<uint32_t>(state.range(0)));
  timeBruteForce(state, *f->bruteForce, f->lights, kernel);
  state.counters["lights/s"] = benchmark::Counter(static_cast<double>(f->lights.size()), benchmark::Counter::kIsIterationInvariantRate);
}

// Lights for the outside hierarchy: half point lights outside the box at box-coordinate distances
// 1..1000 (log-uniform, random directions), half directional lights.
std::vector<glm::vec4> outsideLights(const sombra::OutsideGeometry& g, uint32_t count) {
  std::mt19937 rng(2000);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<glm::vec4> lights;
  for (uint32_t i = 0; i < count; ++i) {
    glm::dvec3 d(normal(rng), normal(rng), normal(rng));
    d /= std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    if (i % 2) {
      lights.emplace_back(glm::vec3(g.half() * d), 0.0f);
    } else {
      const double r = 1.001 * std::pow(1000.0, unit(rng));
      lights.emplace_back(glm::vec3(g.center() + g.half() * d * r), 1.0f);
    }
  }
  return lights;
}

struct OutsideFixture {
  const Prepared* scene;
  sombra::Octree octree;
  double buildSeconds = 0.0;
  std::unique_ptr<sombra::OctreeExtractor> extractor;
  std::unique_ptr<sombra::SilhouetteExtractor> bruteForce;
  std::vector<glm::vec4> lights;
};

// The octree of depth 3 with an outside hierarchy of the given depth (last band from 16 half extents).
OutsideFixture* outsideFixture(const std::string& path, uint32_t outsideDepth) {
  static std::map<std::pair<std::string, uint32_t>, std::unique_ptr<OutsideFixture>> cache;
  auto& slot = cache[{path, outsideDepth}];
  if (!slot) {
    slot = std::make_unique<OutsideFixture>();
    slot->scene = prepared(path);
    sombra::OctreeParameters params = parameters(3);
    slot->octree = sombra::buildOctree(slot->scene->adjacency, slot->scene->scene.bounds(), params);
    params.outsideDepth = outsideDepth;
    const auto start = std::chrono::steady_clock::now();
    slot->octree.outside = sombra::buildOutsideHierarchy(slot->scene->adjacency, slot->octree.geometry, params);
    slot->buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    slot->octree.parameters = params;
    slot->extractor = std::make_unique<sombra::OctreeExtractor>(slot->octree, slot->scene->adjacency);
    slot->bruteForce = std::make_unique<sombra::SilhouetteExtractor>(slot->scene->adjacency);
    slot->bruteForce->planes();
    slot->lights = outsideLights(slot->octree.outside.geometry, 1000);
  }
  return slot.get();
}

// One iteration = the 1000 outside lights; counters: the hierarchy's build time, size and PE tests.
void outsideTraversal(benchmark::State& state, const std::string& path) {
  if (!present(state, path)) return;
  OutsideFixture* f = outsideFixture(path, static_cast<uint32_t>(state.range(0)));
  sombra::Silhouette out;
  size_t edges = 0, potential = 0;
  for (auto _ : state) {
    edges = potential = 0;
    for (const glm::vec4& light : f->lights) {
      sombra::TraversalCounts counts;
      f->extractor->extract(light, out, &counts);
      edges += out.encoded.size();
      potential += counts.potential;
    }
  }
  state.counters["build_s"] = f->buildSeconds;
  state.counters["size_MB"] = f->octree.outside.bytes() / 1048576.0;
  state.counters["ids_M"] = f->octree.outside.storedIds() / 1e6;
  state.counters["pot_avg"] = static_cast<double>(potential) / f->lights.size();
  state.counters["pot_pct"] = 100.0 * potential / f->lights.size() / f->octree.instanceCount;
  state.counters["silhouette_avg"] = static_cast<double>(edges) / f->lights.size();
}

void outsideBruteForce(benchmark::State& state, const std::string& path, sombra::SilhouetteKernel kernel) {
  if (!present(state, path)) return;
  OutsideFixture* f = outsideFixture(path, 1);
  timeBruteForce(state, *f->bruteForce, f->lights, kernel);
}

// Over the outside hierarchy's 1000 lights (outside the box, half of them directional).
void outsideClusterSearch(benchmark::State& state, const std::string& path) {
  if (!present(state, path)) return;
  timeClusterSearch(state, path, outsideFixture(path, 1)->lights);
}

// SOMBRA_SCENES_DIR in the environment overrides the compiled-in location (a copy elsewhere).
const std::string kScenes = std::getenv("SOMBRA_SCENES_DIR") ? std::getenv("SOMBRA_SCENES_DIR") : SOMBRA_SCENES_DIR;
const std::string kSibenik = kScenes + "/sibenik/sibenik.obj";
const std::string kConference = kScenes + "/conference/conference.obj";
const std::string kSponza = kScenes + "/sponza-dabrovic/sponza.obj";
const std::string kDragon = kScenes + "/stanford-dragon/dragon_vrip_res2.ply";
const std::string kSpheres = "spheres:64x64";  // 5.9 M unique edges

constexpr auto kMasks = sombra::OctreeCompression::Bitmask8;
constexpr auto kAllSiblings = sombra::OctreeCompression::AllSiblings;
BENCHMARK_CAPTURE(octreeBuild, sibenik, kSibenik, kMasks)->DenseRange(3, 5)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(octreeBuild, sibenik_all_siblings, kSibenik, kAllSiblings)->DenseRange(3, 4)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(octreeBuild, sponza, kSponza, kMasks)->DenseRange(3, 5)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(octreeBuild, conference, kConference, kMasks)->DenseRange(3, 5)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_CAPTURE(octreeBuild, dragon_res2, kDragon, kMasks)->DenseRange(3, 4)->Iterations(1)->Unit(benchmark::kSecond);

BENCHMARK_CAPTURE(octreeTraversal, conference_scalar, kConference, sombra::SilhouetteKernel::Scalar)->Arg(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(octreeTraversal, conference_simd, kConference, sombra::SilhouetteKernel::Simd)->Arg(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(octreeTraversal, conference_simd_windows, kConference, sombra::SilhouetteKernel::Simd, sombra::TraversalOrder::Windows)->Arg(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(octreeTraversal, conference_scalar_windows, kConference, sombra::SilhouetteKernel::Scalar, sombra::TraversalOrder::Windows)->Arg(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bruteForce, conference_scalar, kConference, sombra::SilhouetteKernel::Scalar)->Arg(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bruteForce, conference_simd, kConference, sombra::SilhouetteKernel::Simd)->Arg(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(clusterSearch, conference_simd, kConference)->Arg(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bruteForce, conference_threads, kConference, sombra::SilhouetteKernel::Threads)->Arg(5)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(octreeTraversal, conference_threads, kConference, sombra::SilhouetteKernel::Threads)->Arg(5)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(outsideTraversal, conference, kConference)->DenseRange(1, 4)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(outsideBruteForce, conference_scalar, kConference, sombra::SilhouetteKernel::Scalar)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(outsideBruteForce, conference_simd, kConference, sombra::SilhouetteKernel::Simd)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(outsideClusterSearch, conference_simd, kConference)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(outsideTraversal, sibenik, kSibenik)->DenseRange(1, 4)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(outsideBruteForce, sibenik_simd, kSibenik, sombra::SilhouetteKernel::Simd)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(outsideClusterSearch, sibenik_simd, kSibenik)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(octreeTraversal, spheres64_simd, kSpheres, sombra::SilhouetteKernel::Simd)->DenseRange(3, 4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(octreeTraversal, spheres64_simd_windows, kSpheres, sombra::SilhouetteKernel::Simd, sombra::TraversalOrder::Windows)->DenseRange(3, 4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bruteForce, spheres64_simd, kSpheres, sombra::SilhouetteKernel::Simd)->DenseRange(3, 4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(clusterSearch, spheres64_simd, kSpheres)->DenseRange(3, 4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(octreeTraversal, spheres64_threads, kSpheres, sombra::SilhouetteKernel::Threads)->DenseRange(3, 4)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bruteForce, spheres64_threads, kSpheres, sombra::SilhouetteKernel::Threads)->DenseRange(3, 4)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(octreeTraversal, sibenik_simd, kSibenik, sombra::SilhouetteKernel::Simd)->Arg(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bruteForce, sibenik_simd, kSibenik, sombra::SilhouetteKernel::Simd)->Arg(5)->Unit(benchmark::kMillisecond);

}  // namespace
