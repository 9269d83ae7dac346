// The work counters (MethodOptions::workCounters): exact counts on a scene whose TOP tree and
// traversals are known by hand, and masks that counting leaves bit for bit the same.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_renderer.hpp"
#include "reference/hand_scenes.hpp"
#include "sombra/image/mask_metrics.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/scene/scene.hpp"
#include "sombra/topology/closed_parts.hpp"

namespace sombra {
namespace {

constexpr uint32_t kWidth = 64;
constexpr uint32_t kHeight = 48;

// Light (0, 10, 0). Occluder O (triangle 0) at y = 2 with corners a = (0, 2, -1), b, c; at y = 0
// its shadow is the triangle (0, -1.25), (+-1.25, 1.25) in (x, z). S (triangle 1) on the ground
// lies inside that shadow, R (triangle 2) on the ground beyond the shadow of a, outside both planes
// of O through a and the light. Inserted in the order O, S, R (dpsv_frusta.comp.glsl's permutation
// of three indices, and their order from the light too): O is the root; S is wholly inside O's
// frustum and behind its cap, so left out; R goes to the outside child of O's first edge node,
// whichever of a's edges that is. So every sample enters O's nodes 0..3 (4 nodes) except
// R's, which enter O's node 0 and R's four (5): S's reach O's capping decision, shadowed, O's
// reach their own triangle's, R's theirs, and no child is left.
Scene handTree() {
  Scene scene;
  scene.name = "work-counters-tree";
  scene.positions = {{0.0f, 2.0f, -1.0f},   {1.0f, 2.0f, 1.0f},    {-1.0f, 2.0f, 1.0f},   // O
                     {-0.3f, 0.0f, 0.5f},   {0.3f, 0.0f, 0.5f},    {0.0f, 0.0f, 0.0f},    // S
                     {-0.4f, 0.0f, -2.5f},  {0.4f, 0.0f, -2.5f},   {0.0f, 0.0f, -4.0f}};  // R
  scene.triangles = {{0, 1, 2}, {3, 4, 5}, {6, 7, 8}};
  scene.meshes.push_back({"hand-tree", 0, 3, glm::vec3(0.8f)});
  scene.light = glm::vec4(0.0f, 10.0f, 0.0f, 1.0f);
  scene.camera = test::lookingAt({0.0f, 6.0f, -8.0f}, {0.0f, 0.0f, -1.0f});
  return scene;
}

gpu::MethodOptions dpsv(const std::string& traversal, bool coherent, bool counting) {
  gpu::MethodOptions options = test::singleFrame("dpsv");
  gpu::setOptionValue(options, gpu::MethodOption::DpsvTraversal, traversal);
  options.dpsv.coherent = coherent;
  options.workCounters = counting;
  return options;
}

struct Traversal {
  std::string name;
  bool coherent;
};
const std::vector<Traversal> kTraversals = {{"stack", true}, {"stack", false}, {"hybrid", true}, {"stackless", false}};

std::map<std::string, double> countsOf(gpu::Renderer& renderer, const Scene& scene, const gpu::MethodOptions& options,
                                       const gpu::FrameView& view) {
  const gpu::PathTimes times = renderer.renderPath(scene, kWidth, kHeight, options, {view}, 1);
  EXPECT_EQ(times.frameCounts.size(), 1u);
  return times.frameCounts.empty() ? std::map<std::string, double>() : times.frameCounts.front();
}

// The distance of p from the plane through the light and corners u, v.
double planeDistance(const glm::dvec3& light, const glm::dvec3& u, const glm::dvec3& v, const glm::dvec3& p) {
  const glm::dvec3 n = glm::normalize(glm::cross(u - light, v - light));
  return std::abs(glm::dot(n, p - light));
}

TEST(GpuWorkCounters, DpsvNodesPerSampleOnAHandTree) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = handTree();
  const gpu::FrameView view{scene.camera, {scene.light}};
  const gpu::Rendering r = renderer.render(scene, kWidth, kHeight, dpsv("stack", true, false), view);
  uint64_t seen[3] = {0, 0, 0};
  const glm::dvec3 light(scene.light), a(scene.positions[0]), b(scene.positions[1]), c(scene.positions[2]);
  for (size_t i = 0; i < r.gbuffer.triangle.size(); ++i) {
    const uint32_t t = r.gbuffer.triangle[i];
    if (t == GBuffer::kNoHit) continue;
    ASSERT_LT(t, 3u);
    ++seen[t];
    // O's samples are clear of its edge planes (else they would visit R's node too).
    if (t == 0) {
      const glm::dvec3 p(r.gbuffer.position[i]);
      ASSERT_GT(std::min({planeDistance(light, a, b, p), planeDistance(light, b, c, p), planeDistance(light, c, a, p)}),
                1e-3)
          << "pixel " << i;
    }
    // S is shadowed, O and R lit.
    EXPECT_EQ(r.masks[0][i], t == 1 ? 0 : 1) << "pixel " << i << " of triangle " << t;
  }
  ASSERT_GT(seen[0], 0u);
  ASSERT_GT(seen[1], 0u);
  ASSERT_GT(seen[2], 0u);
  const uint64_t samples = seen[0] + seen[1] + seen[2];
  const uint64_t nodes = 4 * (seen[0] + seen[1]) + 5 * seen[2];
  // 99% of the samples enter at most 4 nodes where 4-node samples are that many.
  const double p99 = double(seen[0] + seen[1]) >= std::ceil(0.99 * double(samples)) ? 4.0 : 5.0;
  for (const Traversal& traversal : kTraversals) {
    SCOPED_TRACE(testing::Message() << traversal.name << (traversal.coherent ? " coherent" : ""));
    const auto counts = countsOf(renderer, scene, dpsv(traversal.name, traversal.coherent, true), view);
    EXPECT_EQ(counts.count("dpsv_samples") ? counts.at("dpsv_samples") : -1.0, double(samples));
    EXPECT_EQ(counts.count("dpsv_nodes") ? counts.at("dpsv_nodes") : -1.0, double(nodes));
    EXPECT_EQ(counts.count("dpsv_nodes_p99") ? counts.at("dpsv_nodes_p99") : -1.0, p99);
    EXPECT_DOUBLE_EQ(counts.count("dpsv_nodes_per_sample") ? counts.at("dpsv_nodes_per_sample") : -1.0,
                     double(nodes) / double(samples));
  }
  // Without counting, no counts.
  EXPECT_EQ(countsOf(renderer, scene, dpsv("stack", true, false), view).count("dpsv_nodes"), 0u);
  test::expectNoValidationErrors(renderer);
}

double countOf(const std::map<std::string, double>& counts, const std::string& key) {
  return counts.count(key) ? counts.at(key) : -1.0;
}

// The ball tree of handTree(): O and R are large (a corner farther from their centroid than a
// quarter of the scene's half-diagonal), S is not, so the root's children are the leaves {O, R}
// and {S}. Every sample tests the root's ball and both children's (3); S's segment to the light
// meets both, the nearer-passing {O, R} first, whose O shadows it (1 triangle); O's and R's
// segments pass far from S's ball, and they decide O and R (2).
TEST(GpuWorkCounters, MtsvBallsAndTrianglesOnAHandTree) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = handTree();
  const gpu::FrameView view{scene.camera, {scene.light}};
  gpu::MethodOptions options = test::singleFrame("mtsv");
  const gpu::Rendering r = renderer.render(scene, kWidth, kHeight, options, view);
  uint64_t seen[3] = {0, 0, 0};
  for (const uint32_t t : r.gbuffer.triangle)
    if (t != GBuffer::kNoHit) ++seen[t];
  ASSERT_GT(seen[0] * seen[1] * seen[2], 0u);
  const uint64_t samples = seen[0] + seen[1] + seen[2];
  options.workCounters = true;
  const auto counts = countsOf(renderer, scene, options, view);
  EXPECT_EQ(countOf(counts, "mtsv_samples"), double(samples));
  EXPECT_EQ(countOf(counts, "mtsv_nodes"), double(3 * samples));
  EXPECT_EQ(countOf(counts, "mtsv_nodes_p99"), 3.0);
  EXPECT_EQ(countOf(counts, "mtsv_triangle_tests"), double(seen[1] + 2 * (seen[0] + seen[2])));
  const double testsP99 = double(seen[1]) >= std::ceil(0.99 * double(samples)) ? 1.0 : 2.0;
  EXPECT_EQ(countOf(counts, "mtsv_triangle_tests_p99"), testsP99);
  test::expectNoValidationErrors(renderer);
}

// The other counting methods: the same masks with counting, and every sample counted once per
// light. ptsv's root is tested once per triangle and light that the light's closed parts keep.
TEST(GpuWorkCounters, CountingLeavesTheOtherMasksTheSame) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  const gpu::FrameView view{scene.camera, {scene.light, glm::vec4(0.4f, 1.0f, 0.3f, 0.0f)}};
  for (const std::string method : {"mtsv", "dpm", "ofts", "ptsv", "cptsv"}) {
    SCOPED_TRACE(method);
    gpu::MethodOptions options = test::singleFrame(method);
    const gpu::Rendering plain = renderer.render(scene, kWidth, kHeight, options, view);
    options.workCounters = true;
    const gpu::Rendering counted = renderer.render(scene, kWidth, kHeight, options, view);
    ASSERT_EQ(plain.masks.size(), 2u);
    ASSERT_EQ(counted.masks.size(), 2u);
    for (size_t light = 0; light < 2; ++light) EXPECT_EQ(plain.masks[light], counted.masks[light]) << "light " << light;
    uint64_t hits = 0;
    for (const uint32_t t : plain.gbuffer.triangle) hits += t != GBuffer::kNoHit;
    const auto counts = countsOf(renderer, scene, options, view);
    if (method == "ptsv" || method == "cptsv") {
      const std::string prefix = method + "_cell_tests_level";
      int top = 0;
      double root = -1.0;
      for (const auto& [key, value] : counts)
        if (key.rfind(prefix, 0) == 0 && std::stoi(key.substr(prefix.size())) > top) {
          top = std::stoi(key.substr(prefix.size()));
          root = value;
        }
      const ClosedParts parts(scene);
      double kept = 0.0;
      for (const glm::vec4& light : view.lights) {
        const std::vector<uint8_t> dropped = parts.dropped(light);
        kept += double(std::count(dropped.begin(), dropped.end(), uint8_t(0)));
      }
      EXPECT_LT(kept, double(2 * scene.triangles.size()));
      EXPECT_EQ(root, kept);
    } else {
      EXPECT_EQ(countOf(counts, method + "_samples"), double(2 * hits));
    }
  }
  test::expectNoValidationErrors(renderer);
}

// Counting is a build of the shader that leaves every decision alone: the same masks with it, for
// a point and a directional light, and the samples of both lights summed.
TEST(GpuWorkCounters, CountingLeavesTheDpsvMaskTheSame) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  const gpu::FrameView view{scene.camera, {scene.light, glm::vec4(0.4f, 1.0f, 0.3f, 0.0f)}};
  for (const Traversal& traversal : kTraversals) {
    SCOPED_TRACE(testing::Message() << traversal.name << (traversal.coherent ? " coherent" : ""));
    const auto options = [&](bool counting) { return dpsv(traversal.name, traversal.coherent, counting); };
    const gpu::Rendering plain = renderer.render(scene, kWidth, kHeight, options(false), view);
    const gpu::Rendering counted = renderer.render(scene, kWidth, kHeight, options(true), view);
    ASSERT_EQ(plain.masks.size(), 2u);
    ASSERT_EQ(counted.masks.size(), 2u);
    uint64_t hits = 0;
    for (const uint32_t t : plain.gbuffer.triangle) hits += t != GBuffer::kNoHit;
    for (size_t light = 0; light < 2; ++light) {
      EXPECT_EQ(plain.masks[light], counted.masks[light]) << "light " << light;
      EXPECT_NE(std::count(plain.masks[light].begin(), plain.masks[light].end(), 0), 0) << "light " << light;
    }
    const auto counts = countsOf(renderer, scene, options(true), view);
    EXPECT_EQ(counts.count("dpsv_samples") ? counts.at("dpsv_samples") : -1.0, double(2 * hits));
  }
  test::expectNoValidationErrors(renderer);
}

// The spheres' camera moved `back` back along its direction, its field narrowed to the same view
// of the spheres' centre: the camera's rounding into the local frame (an ulp of |o|,
// gbuffer_sample.glslh) then gives every sample a G-buffer error that grows with `back`. (From the
// spheres' own camera no sample's box is wider than its texel since projectionError() is tight.)
Camera farCamera(const Scene& scene, float back) {
  Bounds bounds;
  for (const glm::vec3& p : scene.positions) bounds.extend(p);
  Camera c = scene.camera;
  const float near = glm::length(bounds.center() - c.position);
  c.position -= back * glm::normalize(c.direction);
  const float half = std::tan(glm::radians(0.5f * c.fovYDegrees)) * near / (near + back);
  c.fovYDegrees = 2.0f * glm::degrees(std::atan(half));
  return c;
}

// A dpm sample whose texel is not known to within half the grid's margin tests the lists of the
// texels its error box meets, not every triangle (dpm_shadow.comp.glsl): on a 256-texel grid, the
// spheres seen from 100 units back, one sample is such on lavapipe (sending the box samples to
// every triangle makes this test fail), and none tests every triangle, so every decision is of a
// listed triangle, while the mask stays the 16-texel grid's bit for bit (from 300 back one box
// reaches past its face, which dpm sends to every triangle).
constexpr uint32_t kFineGridSize = 256;
TEST(GpuWorkCounters, DpmSamplesOfSmallErrorBoxesTestTheirTexelsLists) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  const gpu::FrameView view{farCamera(scene, 100.0f), {scene.light}};
  gpu::MethodOptions options = test::singleFrame("dpm");
  options.lightGrid.dpmSize = 16;
  const gpu::Rendering coarse = renderer.render(scene, kWidth, kHeight, options, view);
  options.lightGrid.dpmSize = kFineGridSize;
  options.workCounters = true;
  const gpu::Rendering fine = renderer.render(scene, kWidth, kHeight, options, view);
  ASSERT_EQ(coarse.masks.size(), 1u);
  ASSERT_EQ(fine.masks.size(), 1u);
  EXPECT_EQ(coarse.masks[0], fine.masks[0]);
  EXPECT_NE(std::count(fine.masks[0].begin(), fine.masks[0].end(), 0), 0);
  const auto counts = countsOf(renderer, scene, options, view);
  EXPECT_EQ(countOf(counts, "dpm_every_triangle_samples"), 0.0);
  EXPECT_LE(countOf(counts, "dpm_triangle_tests"), countOf(counts, "dpm_list_length"))
      << "decisions beyond the lists' triangles";
  test::expectNoValidationErrors(renderer);
}

// An ofts sample whose texel is not known to within half the grid's margin joins the lists of
// every texel its error box meets, the nodes beyond its first from the pool (ofts_samples.comp.glsl):
// the spheres seen from 300 units back, on a 256-texel grid such samples take pool nodes (37 on
// lavapipe) and none tests every triangle, while the mask stays the 16-texel grid's bit for bit;
// on a 1024-texel grid a box spans more than 4 texels a side (ofts_wide_box_samples), still
// listed. With a pool of one node the samples whose nodes do not fit test every triangle instead,
// counted, to the same mask (none of them counted wide: only listed samples are).
TEST(GpuWorkCounters, OftsSamplesOfSmallErrorBoxesJoinTheirTexelsLists) {
  gpu::Renderer& renderer = test::validatedRenderer();
  const Scene scene = loadScene("spheres:3x3:segments=16");
  const gpu::FrameView view{farCamera(scene, 300.0f), {scene.light}};
  gpu::MethodOptions options = test::singleFrame("ofts");
  options.lightGrid.oftsSize = 16;
  const gpu::Rendering coarse = renderer.render(scene, kWidth, kHeight, options, view);
  ASSERT_EQ(coarse.masks.size(), 1u);
  EXPECT_NE(std::count(coarse.masks[0].begin(), coarse.masks[0].end(), 0), 0);
  options.lightGrid.oftsSize = kFineGridSize;
  options.workCounters = true;
  {
    SCOPED_TRACE("the default pool");
    const gpu::Rendering fine = renderer.render(scene, kWidth, kHeight, options, view);
    ASSERT_EQ(fine.masks.size(), 1u);
    EXPECT_EQ(coarse.masks[0], fine.masks[0]);
    const auto counts = countsOf(renderer, scene, options, view);
    EXPECT_EQ(countOf(counts, "ofts_every_triangle_samples"), 0.0);
    EXPECT_EQ(countOf(counts, "ofts_pool_full_samples"), 0.0);
    EXPECT_GT(countOf(counts, "ofts_pool_nodes"), 0.0);
  }
  {
    SCOPED_TRACE("a 1024-texel grid");
    gpu::MethodOptions finer = options;
    finer.lightGrid.oftsSize = 1024;
    const gpu::Rendering wide = renderer.render(scene, kWidth, kHeight, finer, view);
    ASSERT_EQ(wide.masks.size(), 1u);
    EXPECT_EQ(coarse.masks[0], wide.masks[0]);
    const auto counts = countsOf(renderer, scene, finer, view);
    EXPECT_GT(countOf(counts, "ofts_wide_box_samples"), 0.0);
    EXPECT_EQ(countOf(counts, "ofts_every_triangle_samples"), 0.0);
  }
  {
    SCOPED_TRACE("a pool of one node");
    options.testHooks.oftsPoolNodes = 1;
    const gpu::Rendering full = renderer.render(scene, kWidth, kHeight, options, view);
    ASSERT_EQ(full.masks.size(), 1u);
    EXPECT_EQ(coarse.masks[0], full.masks[0]);
    const auto counts = countsOf(renderer, scene, options, view);
    EXPECT_GT(countOf(counts, "ofts_pool_full_samples"), 0.0);
    EXPECT_EQ(countOf(counts, "ofts_every_triangle_samples"), countOf(counts, "ofts_pool_full_samples"));
    EXPECT_LE(countOf(counts, "ofts_pool_nodes"), 1.0);
    EXPECT_EQ(countOf(counts, "ofts_wide_box_samples"), 0.0);
  }
  test::expectNoValidationErrors(renderer);
}

}  // namespace
}  // namespace sombra
