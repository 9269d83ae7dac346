// Method hssv against cssv: both count the reference-edge silhouette's volumes, hssv from the
// octree traversal of the light's path (or, for lights the octree does not cover, from cssv's
// brute-force kernel) or from its edge clusters, so their masks agree bit for bit wherever the
// light is; and hssv with its octree's IDs compressed (decoded in the kernel) against expanded
// ones.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "methods/hssv/hssv_octree_buffers.hpp"
#include "missing_scenes.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/octree/build.hpp"
#include "sombra/octree/edge_clusters.hpp"
#include "sombra/octree/id_blocks.hpp"
#include "sombra/octree/geometry.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/topology/adjacency.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 160;
constexpr uint32_t kHeight = 120;
constexpr uint32_t kHssvDepth = 4;         // hssv_method.cpp
constexpr uint32_t kHssvOutsideDepth = 2;  // hssv_method.cpp

// The octree hssv builds for `scene` at its defaults, compressed.
Octree hssvOctree(const Scene& scene) {
  OctreeParameters parameters;
  parameters.depth = kHssvDepth;
  parameters.outsideDepth = kHssvOutsideDepth;
  return buildOctree(buildAdjacency(scene), scene.bounds(), parameters, {0, true});
}

struct Case {
  std::string name;
  std::string spec;  // procedural spec or file under SOMBRA_SCENES_DIR
  bool file = false;
  std::optional<Camera> camera;
  std::optional<glm::vec4> light;  // instead of the scene's
};

std::vector<Case> cases() {
  Camera sponzaInside;  // gpu_exactness_test's view of the Sponza atrium, lit from inside
  sponzaInside.position = glm::vec3(-14.0f, 3.0f, 0.0f);
  sponzaInside.direction = glm::vec3(1.0f, 0.15f, 0.0f);
  sponzaInside.fovYDegrees = 70.0f;
  return {{"default", "default", false, std::nullopt, std::nullopt},
          {"cube-edge", "cube-edge", false, std::nullopt, std::nullopt},
          {"spheres", "spheres:3x3:segments=16", false, std::nullopt, std::nullopt},
          {"teapot", "utah-teapot/teapot.obj", true, std::nullopt, std::nullopt},
          {"sponza", "sponza-dabrovic/sponza.obj", true, sponzaInside, glm::vec4(0.0f, 12.0f, 0.0f, 1.0f)}};
}

// Case `c`'s scene with its camera and light; nullopt where its file is missing (`missing` says so).
std::optional<Scene> caseScene(const Case& c, test::MissingScenes& missing) {
  const std::string path = c.file ? std::string(SOMBRA_SCENES_DIR) + "/" + c.spec : c.spec;
  if (c.file && !missing.present(path)) return std::nullopt;
  Scene scene = loadScene(path);
  if (c.camera) scene.camera = *c.camera;
  if (c.light) scene.light = *c.light;
  return scene;
}

// Point lights inside hssv's octree: on voxel boundaries of every level (the box centre's planes,
// 15/16 on the lowest level, 1/4 and 1/8 of higher ones), the root box's max corner (the closed
// box's last voxel), one off every boundary, and the scene's own light where it is inside.
std::vector<glm::vec4> lightsInside(const Scene& scene) {
  const OctreeGeometry geometry(scene.bounds(), kHssvDepth, 1.0f);
  const glm::dvec3 low = geometry.rootMin(), size = geometry.rootMax() - geometry.rootMin();
  std::vector<glm::vec4> lights;
  for (const glm::dvec3& f : {glm::dvec3(0.5, 0.9375, 0.5), glm::dvec3(0.25, 0.75, 0.125), glm::dvec3(1.0),
                              glm::dvec3(0.3, 0.8, 0.6)})
    lights.emplace_back(glm::vec3(low + f * size), 1.0f);
  if (scene.light.w == 1.0f && geometry.lowestVoxel(glm::vec3(scene.light))) lights.push_back(scene.light);
  for (const glm::vec4& light : lights) EXPECT_TRUE(geometry.lowestVoxel(glm::vec3(light)).has_value());
  return lights;
}

// Lights hssv's outside hierarchy holds: point lights above the root box, just outside its max
// corner and far away, and directional lights of several magnitudes.
std::vector<glm::vec4> lightsOutside(const Scene& scene) {
  const OctreeGeometry geometry(scene.bounds(), kHssvDepth, 1.0f);
  const glm::dvec3 centre = 0.5 * (geometry.rootMin() + geometry.rootMax());
  const glm::dvec3 size = geometry.rootMax() - geometry.rootMin();
  glm::vec3 corner(geometry.rootMax());
  for (int a = 0; a < 3; ++a) corner[a] = std::nextafter(corner[a], INFINITY);
  return {glm::vec4(glm::vec3(centre + glm::dvec3(0.1, 2.0, 0.2) * size), 1.0f),
          glm::vec4(corner, 1.0f),
          glm::vec4(glm::vec3(centre + glm::dvec3(-300.0, 500.0, 120.0) * size), 1.0f),
          glm::vec4(0.3f, 1.0f, 0.2f, 0.0f),
          glm::vec4(-3e-5f, -1e-5f, 2e-5f, 0.0f),
          glm::vec4(4e5f, 9e5f, -1e5f, 0.0f)};
}

// Lights a hair off triangle planes (1e-7 .. 1e-5 of the box, either side, over a centroid), on an
// edge and on a vertex of the scene: in the octree or, above the box, in its outside hierarchy.
std::vector<glm::vec4> lightsNearGeometry(const Scene& scene) {
  const OctreeGeometry geometry(scene.bounds(), kHssvDepth, 1.0f);
  const glm::dvec3 size = geometry.rootMax() - geometry.rootMin();
  const double extent = std::max({size.x, size.y, size.z});
  std::vector<glm::vec4> lights;
  for (size_t k = 0; k < 3; ++k) {
    const glm::uvec3 t = scene.triangles[(k * 7919) % scene.triangles.size()];
    const glm::dvec3 a(scene.positions[t.x]), b(scene.positions[t.y]), c(scene.positions[t.z]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) == 0.0) continue;
    const double offset = (k % 2 ? -1.0 : 1.0) * extent * std::pow(10.0, -7.0 + double(k));
    lights.emplace_back(glm::vec3((a + b + c) / 3.0 + glm::normalize(n) * offset), 1.0f);
    lights.emplace_back(glm::vec3(glm::mix(a, b, 0.37)), 1.0f);
    lights.emplace_back(scene.positions[t.z], 1.0f);
  }
  return lights;
}

uint64_t shadowed(const std::vector<uint8_t>& mask) {
  uint64_t n = 0;
  for (const uint8_t m : mask) n += m == 0;
  return n;
}

// One frame of hssv with its octree for every light (--hssv-hierarchy octree).
gpu::MethodOptions octreeFrame(bool zPass = false) {
  gpu::MethodOptions options = test::singleFrame("hssv", zPass);
  options.hssv.hierarchy = gpu::HssvOptions::Hierarchy::Octree;
  return options;
}

// hssv's (its octree) and cssv's masks of `scene`; `octree` says whether hssv must have traversed
// the octree (its stage "edge_ranges") or taken the fallback.
void expectSameMask(gpu::Renderer& renderer, const Scene& scene, bool octree, bool zPass = false) {
  const gpu::MethodOptions options = octreeFrame(zPass);
  const gpu::Rendering hssv = renderer.render(scene, kWidth, kHeight, options);
  const gpu::Rendering cssv = renderer.render(scene, kWidth, kHeight, test::singleFrame("cssv", zPass));
  const MaskComparison m = compareMasks(kWidth, kHeight, cssv.masks.front(), hssv.masks.front());
  std::printf("%s light (%g, %g, %g, %g)%s: %llu of %u pixels shadowed by cssv, %llu differ\n", scene.name.c_str(),
              scene.light.x, scene.light.y, scene.light.z, scene.light.w, zPass ? " z-pass" : "",
              (unsigned long long)shadowed(cssv.masks.front()), kWidth * kHeight, (unsigned long long)m.differing);
  EXPECT_EQ(m.differing, 0u) << m.missingShadow << " missing, " << m.extraShadow << " extra shadow";
  EXPECT_EQ(hssv.stageMs.count("edge_ranges"), octree ? 1u : 0u);
  EXPECT_EQ(hssv.stageMs.count("silhouette"), 1u);
}

TEST(GpuHssv, SameMaskAsCssvForLightsInsideAndOutsideTheOctree) {
  gpu::Renderer& renderer = test::validatedRenderer();
  test::MissingScenes missing;
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    std::optional<Scene> loaded = caseScene(c, missing);
    if (!loaded) continue;
    Scene& scene = *loaded;
    for (const glm::vec4& light : lightsInside(scene)) {
      scene.light = light;
      expectSameMask(renderer, scene, true);
    }
    for (const glm::vec4& light : lightsOutside(scene)) {
      scene.light = light;
      expectSameMask(renderer, scene, true);
    }
  }
  test::expectNoValidationErrors(renderer);
  missing.skipIfAny();
}

TEST(GpuHssv, SameMaskAsCssvForLightsAtTheGeometryAndFarFromTheOrigin) {
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const float shift : {0.0f, 65536.0f}) {
    Scene scene = loadScene("spheres:3x3:segments=16");
    for (glm::vec3& p : scene.positions) p += glm::vec3(shift);
    scene.camera.position += glm::vec3(shift);
    for (const glm::vec4& light : lightsNearGeometry(scene)) {
      scene.light = light;
      expectSameMask(renderer, scene, true);
    }
  }
  test::expectNoValidationErrors(renderer);
}

// hssv's with its edge clusters (--hssv-hierarchy clusters, or auto for a directional light) and
// cssv's masks of `scene` at 128x96; returns cssv's shadowed pixels.
uint64_t expectSameMaskWithClusters(gpu::Renderer& renderer, const Scene& scene,
                                    gpu::HssvOptions::Hierarchy hierarchy = gpu::HssvOptions::Hierarchy::Clusters) {
  constexpr uint32_t kW = 128, kH = 96;
  gpu::MethodOptions options = test::singleFrame("hssv");
  options.hssv.hierarchy = hierarchy;
  const gpu::Rendering hssv = renderer.render(scene, kW, kH, options);
  const gpu::Rendering cssv = renderer.render(scene, kW, kH, test::singleFrame("cssv"));
  const MaskComparison m = compareMasks(kW, kH, cssv.masks.front(), hssv.masks.front());
  const uint64_t shadow = shadowed(cssv.masks.front());
  std::printf("%s light (%g, %g, %g, %g), clusters: %llu of %u pixels shadowed by cssv, %llu differ\n",
              scene.name.c_str(), scene.light.x, scene.light.y, scene.light.z, scene.light.w,
              (unsigned long long)shadow, kW * kH, (unsigned long long)m.differing);
  EXPECT_EQ(m.differing, 0u) << m.missingShadow << " missing, " << m.extraShadow << " extra shadow";
  EXPECT_EQ(hssv.stageMs.count("edge_ranges"), 0u);
  EXPECT_EQ(hssv.stageMs.count("edge_clusters_cpu"), 1u);  // the clusters' path, not brute force
  EXPECT_EQ(hssv.stageMs.count("cluster_list"), 1u);
  return shadow;
}

TEST(GpuHssv, SameMaskAsCssvWithTheEdgeClusters) {
  gpu::Renderer& renderer = test::validatedRenderer();
  test::MissingScenes missing;
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    std::optional<Scene> loaded = caseScene(c, missing);
    if (!loaded) continue;
    Scene& scene = *loaded;
    // The files' scenes (Sponza: 1.6 k clusters) with a light of each kind, the small ones with all.
    const std::vector<glm::vec4> inside = lightsInside(scene), outside = lightsOutside(scene);
    using Lights = std::vector<glm::vec4>;
    for (const glm::vec4& light : c.file ? Lights{inside[0]} : Lights{inside[0], inside[2]}) {
      scene.light = light;
      expectSameMaskWithClusters(renderer, scene);
    }
    const Lights beyond = c.file ? Lights{outside[0], outside[3]}
                                 : Lights{outside[0], outside[2], outside[3], outside[4], outside[5]};
    for (const glm::vec4& light : beyond) {  // auto takes the clusters
      scene.light = light;
      expectSameMaskWithClusters(renderer, scene, gpu::HssvOptions::Hierarchy::Auto);
    }
  }
  for (const float shift : {0.0f, 65536.0f}) {
    Scene scene = loadScene("spheres:3x3:segments=16");
    for (glm::vec3& p : scene.positions) p += glm::vec3(shift);
    scene.camera.position += glm::vec3(shift);
    for (const glm::vec4& light : lightsNearGeometry(scene)) {
      scene.light = light;
      expectSameMaskWithClusters(renderer, scene);
    }
  }
  test::expectNoValidationErrors(renderer);
  missing.skipIfAny();
}

// A floor (y = 0, normal +y) and a wall (x = 0, normal +x) meeting along a fold of 128 edges, and
// a wall at x = -3 facing the light behind them, seen from above. Lights in the floor's plane see
// it edge-on (facing 0) and the first wall from the front: each fold edge has multiplicity 1, and
// the clusters of fold edges hold planes of facing 0 and +1, a bound whose low end is exactly 0.
Scene foldScene() {
  Scene scene;
  scene.name = "fold";
  constexpr uint32_t kSegments = 128;
  const auto quad = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {  // a b c d counter-clockwise
    const uint32_t first = uint32_t(scene.positions.size());
    scene.positions.insert(scene.positions.end(), {a, b, c, d});
    scene.triangles.emplace_back(first, first + 1, first + 2);
    scene.triangles.emplace_back(first, first + 2, first + 3);
  };
  for (uint32_t k = 0; k < kSegments; ++k) {
    const float z0 = 4.0f * float(k) / kSegments, z1 = 4.0f * float(k + 1) / kSegments;
    quad({0, 0, z1}, {2, 0, z1}, {2, 0, z0}, {0, 0, z0});  // floor, normal +y
    quad({0, 0, z0}, {0, 2, z0}, {0, 2, z1}, {0, 0, z1});  // wall, normal +x
  }
  quad({-3, -1, -2}, {-3, 4, -2}, {-3, 4, 6}, {-3, -1, 6});  // receiver, normal +x
  scene.meshes.push_back({"fold", 0, uint32_t(scene.triangles.size()), glm::vec3(0.8f)});
  scene.camera.position = glm::vec3(6.0f, 6.0f, 2.0f);
  scene.camera.direction = glm::vec3(-3.0f, 1.0f, 2.0f) - scene.camera.position;
  return scene;
}

TEST(GpuHssv, ClustersWhosePlanesFaceTheLightOrLieAlongItAreTested) {
  gpu::Renderer& renderer = test::validatedRenderer();
  Scene scene = foldScene();
  for (const glm::vec4& light : {glm::vec4(1.0f, 0.0f, 0.3f, 0.0f), glm::vec4(7.0f, 0.0f, 2.5f, 1.0f)}) {
    scene.light = light;
    EXPECT_GT(expectSameMaskWithClusters(renderer, scene), 0u);  // the wall's shadow on the receiver
  }
  test::expectNoValidationErrors(renderer);
}

// One of hssv's test limits (hssv_method.cpp) set to `value` while it lives:
// SOMBRA_HSSV_CLUSTER_GROUPS, the most work groups of the clusters' second kernel;
// SOMBRA_HSSV_ID_BUFFER_BYTES, the most bytes of each ID buffer.
class HssvLimit {
 public:
  HssvLimit(const char* variable, uint64_t value) : variable_(variable) {
    setenv(variable, std::to_string(value).c_str(), 1);
  }
  ~HssvLimit() { unsetenv(variable_); }
  HssvLimit(const HssvLimit&) = delete;
  HssvLimit& operator=(const HssvLimit&) = delete;

 private:
  const char* variable_;
};

// A list of the clusters not skipped longer than its dispatch (3 work groups, or 1, for the
// spheres' and the fold's several clusters): each work group strides over it, and every listed
// cluster is tested once. A light of each kind.
TEST(GpuHssv, ClusterListLongerThanItsDispatchGivesTheSameMask) {
  gpu::Renderer& renderer = test::validatedRenderer();
  for (const uint32_t groups : {3u, 1u}) {
    const HssvLimit limit("SOMBRA_HSSV_CLUSTER_GROUPS", groups);
    Scene scene = loadScene("spheres:3x3:segments=16");
    const std::vector<glm::vec4> inside = lightsInside(scene), outside = lightsOutside(scene);
    for (const glm::vec4& light : {inside[0], outside[0], outside[3]}) {
      scene.light = light;
      expectSameMaskWithClusters(renderer, scene);
    }
    Scene fold = foldScene();
    fold.light = glm::vec4(1.0f, 0.0f, 0.3f, 0.0f);
    EXPECT_GT(expectSameMaskWithClusters(renderer, fold), 0u);
  }
  test::expectNoValidationErrors(renderer);
}

// hssv's default (auto): the octree for a point light in its box, the clusters for one outside it
// and for a directional light.
TEST(GpuHssv, ByDefaultTheOctreeInsideItsBoxAndTheClustersBeyond) {
  gpu::Renderer& renderer = test::validatedRenderer();
  Scene scene = loadScene("spheres:3x3:segments=16");
  const std::vector<glm::vec4> outside = lightsOutside(scene);
  const std::array<std::pair<glm::vec4, bool>, 3> lights = {
      {{lightsInside(scene)[0], true}, {outside[0], false}, {outside[3], false}}};  // light, octree
  for (const auto& [light, octree] : lights) {
    scene.light = light;
    const gpu::Rendering hssv = renderer.render(scene, kWidth, kHeight, test::singleFrame("hssv"));
    EXPECT_EQ(hssv.stageMs.count("edge_ranges"), octree ? 1u : 0u);
    EXPECT_EQ(hssv.stageMs.count("cluster_list"), octree ? 0u : 1u);
  }
  test::expectNoValidationErrors(renderer);
}

TEST(GpuHssv, LightsBeyondTheHierarchiesTakeBruteForce) {
  gpu::Renderer& renderer = test::validatedRenderer();
  Scene scene = loadScene("spheres:3x3:segments=16");
  // A direction too short for the outside cells' bound (kOutsideMinDirection), a point too far.
  for (const glm::vec4& light : {glm::vec4(1e-20f, 3e-20f, 0.0f, 0.0f), glm::vec4(3e19f, 5e19f, 0.0f, 1.0f)}) {
    scene.light = light;
    expectSameMask(renderer, scene, false);
  }
  test::expectNoValidationErrors(renderer);
}

// Every group's IDs of the octree and its outside hierarchy, in turn.
template <class Visit>
void forEachGroup(const Octree& octree, Visit&& visit) {
  std::vector<uint32_t> ids;
  const auto tree = [&](const std::vector<OctreeGroup>& groups, const std::vector<uint8_t>& bytes) {
    for (const OctreeGroup& g : groups) {
      ids.clear();
      forEachGroupId(bytes.data() + g.byteOffset, g.count, [&](uint32_t id) { ids.push_back(id); });
      visit(ids);
    }
  };
  tree(octree.groups, octree.idBytes);
  for (const OutsideFaceTree& face : octree.outside.faces) tree(face.groups, face.idBytes);
}

uint32_t widthOf(uint32_t span) {
  uint32_t w = 0;
  while (w < 32 && (span >> w) != 0) ++w;
  return w;
}

// Bytes of the IDs on the GPU in each encoding (hssv_octree_buffers.hpp): one uint per stored ID,
// or blocks of 64: two header words and the offsets from the block's first ID in whole words.
uint64_t expandedIdBytes(const Octree& octree) { return 4 * (octree.storedIds() + octree.outside.storedIds()); }
uint64_t compressedIdBytes(const Octree& octree) {
  uint64_t words = 0;
  forEachGroup(octree, [&](const std::vector<uint32_t>& ids) {
    for (size_t first = 0; first < ids.size(); first += 64) {
      const size_t n = std::min<size_t>(64, ids.size() - first);
      words += 2 + (n * widthOf(ids[first + n - 1] - ids[first]) + 31) / 32;
    }
  });
  return 4 * words;
}

// What the decoding must get right: groups of several blocks, cut in several pieces
// (hssv_octree_buffers.hpp), and offsets of 9 bits or more (a width that does not divide 32 puts
// offsets across words).
void expectLongGroupsAndWideBlocks(const Octree& octree) {
  size_t longestGroup = 0;
  uint32_t widestBlock = 0;
  forEachGroup(octree, [&](const std::vector<uint32_t>& ids) {
    longestGroup = std::max(longestGroup, ids.size());
    for (size_t first = 0; first < ids.size(); first += 64) {
      const size_t n = std::min<size_t>(64, ids.size() - first);
      widestBlock = std::max(widestBlock, widthOf(ids[first + n - 1] - ids[first]));
    }
  });
  EXPECT_GT(longestGroup, 2 * size_t{gpu::HssvOctreeBuffers::kPieceIds});
  EXPECT_GE(widestBlock, 9u);
}

// Every instance in one slot; a bounded cluster's instances have oriented planes (two opposite
// triangles of non-zero planes), their q0 and q1 inside its two boxes, their opposites' planes and
// order signs in the slot, and every such instance is in one.
void expectClusterLayout(const Scene& scene) {
  const EdgeAdjacency adjacency = buildAdjacency(scene);
  const EdgeClusterLayout layout = buildEdgeClusters(adjacency);
  constexpr uint32_t kSize = EdgeClusterLayout::kClusterSize;
  ASSERT_EQ(layout.slots.size() % kSize, 0u);
  ASSERT_EQ(layout.bounds.size(), 4 * size_t{layout.boundedClusters});
  ASSERT_EQ(layout.planes.size(), 2 * kSize * size_t{layout.boundedClusters});
  std::vector<uint32_t> seen(adjacency.instanceCount(), 0);
  uint32_t boundedInstances = 0, pairs = 0;
  for (size_t slot = 0; slot < layout.slots.size(); ++slot) {
    const uint32_t word = layout.slots[slot];
    if (word == EdgeClusterLayout::kNoInstance) continue;
    const uint32_t i = EdgeClusterLayout::instanceOf(word);
    ASSERT_LT(i, adjacency.instanceCount());
    ++seen[i];
    const uint32_t cluster = uint32_t(slot / kSize);
    if (cluster >= layout.boundedClusters) {
      EXPECT_EQ(word & 3u, 0u) << "instance " << i;
      continue;
    }
    ++boundedInstances;
    const std::optional<std::array<glm::vec4, 2>> q = orientedPlanes(adjacency, i);
    ASSERT_TRUE(q.has_value()) << "instance " << i;
    // The multiplicity is f(q0) - f(q1) up to its sign for any light (here two of them).
    const uint32_t first = adjacency.instanceFirstOpposite[i];
    for (uint32_t j = 0; j < 2; ++j) {
      EXPECT_EQ(layout.planes[2 * slot + j], adjacency.trianglePlanes[adjacency.oppositeTriangle[first + j]])
          << "instance " << i;
      EXPECT_EQ((word >> (1 - j)) & 1u, adjacency.oppositeOrder[first + j] < 0 ? 1u : 0u) << "instance " << i;
    }
    for (const glm::vec4& light : {glm::vec4(0.3f, 1.0f, 0.2f, 0.0f), glm::vec4(-2.0f, 3.0f, 5.0f, 1.0f)}) {
      int m = 0;
      for (uint32_t o = first; o < first + 2; ++o)
        m += adjacency.oppositeOrder[o] * facing(adjacency.trianglePlanes[adjacency.oppositeTriangle[o]], light);
      EXPECT_EQ(std::abs(m), std::abs(facing((*q)[0], light) - facing((*q)[1], light))) << "instance " << i;
    }
    for (uint32_t j = 0; j < 2; ++j)
      EXPECT_TRUE(glm::all(glm::lessThanEqual(layout.bounds[4 * cluster + 2 * j], (*q)[j])) &&
                  glm::all(glm::lessThanEqual((*q)[j], layout.bounds[4 * cluster + 2 * j + 1])))
          << "instance " << i << " cluster " << cluster;
  }
  for (uint32_t i = 0; i < adjacency.instanceCount(); ++i) {
    EXPECT_EQ(seen[i], 1u) << "instance " << i;
    pairs += orientedPlanes(adjacency, i).has_value();
  }
  EXPECT_EQ(boundedInstances, pairs);
  EXPECT_GT(pairs, adjacency.instanceCount() / 2);
  EXPECT_GT(layout.boundedClusters, 0u);
  EXPECT_LT(layout.boundedClusters, layout.clusterCount());  // the open edges are always tested
}

TEST(GpuHssv, EdgeClustersHoldEveryInstanceOnceAndBoundTheirPlanes) {
  expectClusterLayout(foldScene());
  expectClusterLayout(loadScene("default"));
}

TEST(GpuHssv, CompressedAndExpandedIdsGiveTheSameMaskAndTheirMemory) {
  gpu::Renderer& renderer = test::validatedRenderer();
  // 31 k edge instances: blocks of several thousand. (Sponza, compressed, is in the test above.)
  Scene scene = loadScene("spheres:6x6:segments=24");
  const Octree octree = hssvOctree(scene);
  expectLongGroupsAndWideBlocks(octree);
  const std::vector<glm::vec4> lights = lightsInside(scene);
  for (const glm::vec4& light : {lights[0], lights[2]}) {  // a voxel boundary, the root box's corner
    scene.light = light;
    gpu::MethodOptions options = octreeFrame();
    const gpu::Rendering compressed = renderer.render(scene, kWidth, kHeight, options);
    options.hssv.ids = gpu::HssvOptions::Ids::Expanded;
    const gpu::Rendering expanded = renderer.render(scene, kWidth, kHeight, options);
    EXPECT_EQ(compareMasks(kWidth, kHeight, expanded.masks.front(), compressed.masks.front()).differing, 0u);
    EXPECT_EQ(compressed.stageMs.count("edge_ranges"), 1u);
    EXPECT_EQ(expanded.memoryBytes.at("hssv") - compressed.memoryBytes.at("hssv"),
              expandedIdBytes(octree) - compressedIdBytes(octree));
  }
  gpu::MethodOptions bad = test::singleFrame("hssv");
  bad.hssv.ids = gpu::HssvOptions::Ids(7);
  EXPECT_THROW(renderer.render(scene, kWidth, kHeight, bad), gpu::OptionError);
  test::expectNoValidationErrors(renderer);
}

// The words of each compressed piece in turn (hssv_octree_buffers.hpp: a group's IDs cut in runs
// of kPieceIds), octree then outside hierarchy.
std::vector<uint64_t> compressedPieceWords(const Octree& octree) {
  constexpr size_t kPiece = gpu::HssvOctreeBuffers::kPieceIds;
  std::vector<uint64_t> pieces;
  forEachGroup(octree, [&](const std::vector<uint32_t>& ids) {
    for (size_t piece = 0; piece < ids.size(); piece += kPiece) {
      uint64_t words = 0;
      for (size_t first = piece; first < std::min(ids.size(), piece + kPiece); first += 64) {
        const size_t n = std::min<size_t>(64, ids.size() - first);
        words += 2 + (n * widthOf(ids[first + n - 1] - ids[first]) + 31) / 32;
      }
      pieces.push_back(words);
    }
  });
  return pieces;
}

// The ID buffers of at most `bufferWords` words each that the pieces fill in turn, a piece whole in one.
uint32_t idBuffersFilled(const std::vector<uint64_t>& pieceWords, uint64_t bufferWords) {
  uint32_t buffers = 1;
  uint64_t fill = 0;
  for (const uint64_t words : pieceWords) {
    if (fill + words > bufferWords) ++buffers, fill = 0;
    fill += words;
  }
  return buffers;
}

TEST(GpuHssv, IdsSplitOverSeveralBuffersGiveTheSameMask) {
  gpu::Renderer& renderer = test::validatedRenderer();
  Scene scene = loadScene("spheres:6x6:segments=24");
  const Octree octree = hssvOctree(scene);
  const std::vector<uint64_t> pieceWords = compressedPieceWords(octree);
  uint64_t allWords = 0, largest = 0;
  for (const uint64_t w : pieceWords) allWords += w, largest = std::max(largest, w);
  // A third of the IDs and the largest piece: the pieces fill 2 to 4 buffers.
  const uint64_t bufferWords = allWords / 3 + largest;
  const uint32_t buffers = idBuffersFilled(pieceWords, bufferWords);
  std::printf("%llu ID words in buffers of %llu: %u buffers\n", (unsigned long long)allWords,
              (unsigned long long)bufferWords, buffers);
  EXPECT_GE(buffers, 2u);
  EXPECT_LE(buffers, 4u);
  const std::vector<glm::vec4> inside = lightsInside(scene), outside = lightsOutside(scene);
  for (const glm::vec4& light : {inside[0], inside[2], inside[3], outside[0], outside[3]}) {
    scene.light = light;
    const gpu::Rendering cssv = renderer.render(scene, kWidth, kHeight, test::singleFrame("cssv"));
    const gpu::Rendering one = renderer.render(scene, kWidth, kHeight, octreeFrame());
    const HssvLimit split("SOMBRA_HSSV_ID_BUFFER_BYTES", 4 * bufferWords);
    const gpu::Rendering several = renderer.render(scene, kWidth, kHeight, octreeFrame());
    EXPECT_EQ(compareMasks(kWidth, kHeight, cssv.masks.front(), several.masks.front()).differing, 0u);
    EXPECT_EQ(several.stageMs.count("edge_ranges"), 1u);  // the octree's path, not brute force
    // The same IDs, and a uvec2 marking the end of each buffer but the last.
    EXPECT_EQ(several.memoryBytes.at("hssv") - one.memoryBytes.at("hssv"), 8u * (buffers - 1));
  }
  // Buffers of one word, smaller than any piece (two header words at least): every light takes
  // brute force, with the same mask.
  scene.light = inside[0];
  const HssvLimit tiny("SOMBRA_HSSV_ID_BUFFER_BYTES", 4);
  expectSameMask(renderer, scene, false);
  test::expectNoValidationErrors(renderer);
}

TEST(GpuHssv, SameMaskAsCssvUnderZPass) {
  gpu::Renderer& renderer = test::validatedRenderer();
  Scene scene = loadScene("spheres:3x3:segments=16");
  scene.light = lightsInside(scene).front();
  expectSameMask(renderer, scene, true, true);
  test::expectNoValidationErrors(renderer);
}

TEST(GpuHssv, SameMaskOverAFrameRingAsInOneFrame) {
  // More frames than slots: the ranges and counts of every slot are rewritten.
  gpu::Renderer& renderer = test::validatedRenderer();
  Scene scene = loadScene("spheres:3x3:segments=16");
  scene.light = lightsInside(scene).front();
  const gpu::Rendering one = renderer.render(scene, kWidth, kHeight, octreeFrame());
  gpu::MethodOptions ring = octreeFrame();
  ring.warmupFrames = 2;
  ring.measuredFrames = 5;
  const gpu::Rendering many = renderer.render(scene, kWidth, kHeight, ring);
  EXPECT_EQ(compareMasks(kWidth, kHeight, one.masks.front(), many.masks.front()).differing, 0u);
  EXPECT_EQ(many.stageMs.count("edge_ranges"), 1u);
  test::expectNoValidationErrors(renderer);
}

TEST(GpuHssv, WithoutSubgroupBallotItNamesTheFeature) {
  gpu::Renderer renderer(gpu::DeviceOptions{"", true, {"subgroupBallot"}});
  try {
    renderer.render(loadScene("cube-edge"), kWidth, kHeight, test::singleFrame("hssv"));
    FAIL() << "hssv rendered without subgroupBallot";
  } catch (const UnsupportedError& e) {
    EXPECT_NE(std::string(e.what()).find("method hssv needs subgroupBallot"), std::string::npos) << e.what();
  }
  test::expectNoValidationErrors(renderer);
}

}  // namespace
}  // namespace sombra
