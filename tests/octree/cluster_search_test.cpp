// The edge clusters' CPU search (sombra/octree/cluster_search.hpp) equals brute-force ReferenceEdge
// extraction exactly (same instances, multiplicities and order) for random point lights in and
// around the scene, lights at its vertices and on its edges (exactly in the planes of the
// triangles there), a hair off triangle planes, directional lights at random and parallel to
// triangle planes, also far from the origin and on soups with edges of 1 and 3 or more triangles.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "octree/octree_test_support.hpp"
#include "sombra/octree/cluster_search.hpp"
#include "sombra/silhouette/extractor.hpp"

namespace sombra {
namespace {

std::vector<glm::vec4> clusterLights(const EdgeAdjacency& adj, uint32_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& v : adj.vertices) lo = glm::min(lo, glm::dvec3(v)), hi = glm::max(hi, glm::dvec3(v));
  const glm::dvec3 center = 0.5 * (lo + hi), half = 0.75 * (hi - lo);
  const double size = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  std::uniform_int_distribution<uint32_t> vertex(0, uint32_t(adj.vertices.size() - 1));
  std::uniform_int_distribution<uint32_t> triangle(0, uint32_t(adj.sortedTriangles.size() - 1));
  std::uniform_int_distribution<uint32_t> edge(0, adj.edgeCount() - 1);
  std::normal_distribution<double> normal;
  std::vector<glm::vec4> lights;
  for (uint32_t i = 0; i < count; ++i) {
    const glm::dvec3 t(unit(rng), unit(rng), unit(rng));
    lights.emplace_back(glm::vec3(center + (2.0 * t - 1.0) * half), 1.0f);
    lights.emplace_back(adj.vertices[vertex(rng)], 1.0f);
    const uint32_t e = edge(rng);
    lights.emplace_back(glm::vec3(glm::mix(glm::dvec3(adj.vertices[adj.edgeA[e]]),
                                           glm::dvec3(adj.vertices[adj.edgeB[e]]), unit(rng))),
                        1.0f);
    const glm::uvec3 tri = adj.sortedTriangles[triangle(rng)];
    const glm::dvec3 a(adj.vertices[tri.x]), b(adj.vertices[tri.y]), c(adj.vertices[tri.z]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const glm::dvec3 d(normal(rng), normal(rng), normal(rng));
    lights.emplace_back(glm::vec3(glm::normalize(d)), 0.0f);
    if (glm::length(n) == 0.0) continue;
    const double offset = (i % 2 ? -1.0 : 1.0) * size * std::pow(10.0, -7.0 + 2.0 * unit(rng));
    lights.emplace_back(glm::vec3((a + b + c) / 3.0 + glm::normalize(n) * offset), 1.0f);
    // Parallel to the triangle's plane: its float facing is 0 or within rounding of it.
    const glm::dvec3 along = glm::cross(n, glm::dvec3(i % 3 == 0, i % 3 == 1, i % 3 == 2));
    if (glm::length(along) > 0.0) lights.emplace_back(glm::vec3(glm::normalize(along)), 0.0f);
  }
  for (int axis = 0; axis < 3; ++axis) {
    glm::vec4 l(0.0f);
    l[axis] = 1.0f;
    lights.push_back(l);
    l[axis] = -1.0f;
    lights.push_back(l);
  }
  return lights;
}

// Exactly brute force's silhouette for every light; the bounds skip clusters for some of them.
void expectBruteForce(const EdgeAdjacency& adj, uint32_t count, uint32_t seed) {
  const ClusterExtractor clusters(adj);
  SilhouetteExtractor brute(adj);
  Silhouette out;
  uint64_t skipped = 0;
  for (const glm::vec4& light : clusterLights(adj, count, seed)) {
    ClusterCounts counts;
    clusters.extract(light, out, &counts);
    ASSERT_TRUE(test::sameSilhouette(brute.extract(light, MultiplicityAlgorithm::ReferenceEdge,
                                                   SilhouetteKernel::Simd),
                                     out, light));
    skipped += counts.skipped;
  }
  EXPECT_GT(clusters.boundedClusters(), 0u);
  EXPECT_GT(skipped, 0u);
}

TEST(ClusterSearch, RandomSpheres) { expectBruteForce(test::prepare("random-spheres:6:segments=8").adjacency, 300, 1); }

TEST(ClusterSearch, DefaultScene) { expectBruteForce(test::prepare("default").adjacency, 200, 2); }

// CAD coordinates: the default scene moved by 2^17 on every axis (a float's step there is 1/64).
TEST(ClusterSearch, FarFromTheOrigin) {
  Scene scene = loadScene("default");
  for (glm::vec3& v : scene.positions) v += glm::vec3(131072.0f);
  expectBruteForce(buildAdjacency(scene), 200, 3);
}

// Spheres with a fan of four triangles on one edge, a lone triangle (edges of one triangle) and a
// degenerate one; by default the fan's edge is split into instances of two opposites (one of them
// bounded), with four opposites per instance it is one unbounded instance of four slots.
TEST(ClusterSearch, SoupWithEdgesOfOneAndSeveralTriangles) {
  Scene scene = loadScene("spheres:2x2:segments=8");
  const auto add = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const uint32_t first = uint32_t(scene.positions.size());
    scene.positions.insert(scene.positions.end(), {a, b, c});
    scene.triangles.emplace_back(first, first + 1, first + 2);
    ++scene.meshes.back().triangleCount;
  };
  const glm::vec3 p(0.3f, 2.5f, 0.1f), q(1.4f, 2.6f, 0.2f);
  for (int k = 0; k < 4; ++k) {
    const float angle = 1.3f * float(k) + 0.2f;
    add(p, q, glm::vec3(0.8f, 2.5f + std::cos(angle), 0.1f + std::sin(angle)));
  }
  add(glm::vec3(-2.0f, 0.5f, 1.0f), glm::vec3(-1.0f, 0.7f, 1.5f), glm::vec3(-1.5f, 1.6f, 0.8f));
  add(glm::vec3(2.0f, 0.5f, 1.0f), glm::vec3(3.0f, 0.5f, 1.0f), glm::vec3(4.0f, 0.5f, 1.0f));
  for (const uint32_t opposites : {2u, 4u}) {
    const EdgeAdjacency adj = buildAdjacency(scene, {opposites});
    uint32_t lone = 0, many = 0;
    for (uint32_t e = 0; e < adj.edgeCount(); ++e) {
      lone += adj.oppositeCount(e) == 1;
      many += adj.oppositeCount(e) >= 3;
    }
    EXPECT_GE(lone, 3u);
    EXPECT_EQ(many, 1u);
    expectBruteForce(adj, 200, 4 + opposites);
  }
}

TEST(ClusterSearch, RefusesWhatBruteForceRefuses) {
  const test::PreparedScene p = test::prepare("cube-edge");
  const ClusterExtractor clusters(p.adjacency);
  EXPECT_THROW(clusters.extract(glm::vec4(0.0f, 1.0f, 0.0f, -1.0f)), std::invalid_argument);
  EXPECT_THROW(clusters.extract(glm::vec4(NAN, 1.0f, 0.0f, 1.0f)), std::invalid_argument);
}

}  // namespace
}  // namespace sombra
