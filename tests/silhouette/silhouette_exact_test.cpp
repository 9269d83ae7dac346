// Small scenes whose silhouettes are known analytically: a triangle, a closed tetrahedron, a fin
// of three triangles on one edge; instance splitting does not change per-edge multiplicities.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <tuple>

#include "missing_scenes.hpp"
#include "silhouette/test_support.hpp"
#include "sombra/silhouette/analyze.hpp"
#include "sombra/silhouette/conservation.hpp"
#include "sombra/silhouette/encoding.hpp"
#include "sombra/silhouette/extractor.hpp"

namespace sombra {
namespace {

using Point = std::tuple<float, float, float>;
using DirectedEdge = std::pair<Point, Point>;

Point point(const glm::vec3& v) { return {v.x, v.y, v.z}; }

// Silhouette as multiplicity per directed edge between positions, A->B with A < B.
std::map<DirectedEdge, int> byPosition(const EdgeAdjacency& adj, const Silhouette& s) {
  std::map<DirectedEdge, int> edges;
  for (const uint32_t v : s.encoded) {
    const uint32_t e = adj.instanceEdge[decodeInstance(v, s.bitsPerMultiplicity)];
    edges[{point(adj.vertices[adj.edgeA[e]]), point(adj.vertices[adj.edgeB[e]])}] +=
        decodeMultiplicity(v, s.bitsPerMultiplicity);
  }
  return edges;
}

// The multiplicity m of the edge from p to q as an entry A->B with A < B (Alg. 8 order).
void addDirected(std::map<DirectedEdge, int>& edges, const glm::vec3& p, const glm::vec3& q, int m) {
  if (point(p) < point(q))
    edges[{point(p), point(q)}] += m;
  else
    edges[{point(q), point(p)}] -= m;
}

struct Method {
  MultiplicityAlgorithm algorithm;
  SilhouetteKernel kernel;
};
const Method kMethods[] = {{MultiplicityAlgorithm::Naive, SilhouetteKernel::Scalar},
                           {MultiplicityAlgorithm::Robust3, SilhouetteKernel::Scalar},
                           {MultiplicityAlgorithm::ReferenceEdge, SilhouetteKernel::Scalar},
                           {MultiplicityAlgorithm::ReferenceEdge, SilhouetteKernel::Simd},
                           {MultiplicityAlgorithm::ReferenceEdge, SilhouetteKernel::Threads}};

std::string describe(const Method& m) { return std::string(toString(m.algorithm)) + "/" + toString(m.kernel); }

TEST(SingleTriangle, LightAboveGivesItsThreeEdgesOnce) {
  const glm::vec3 p0(0, 0, 0), p1(1, 0, 0), p2(0, 1, 0);  // counter-clockwise seen from +z
  const Scene scene = test::handScene({p0, p1, p2}, {{0, 1, 2}});
  const EdgeAdjacency adj = buildAdjacency(scene);
  std::map<DirectedEdge, int> above;
  addDirected(above, p0, p1, 1);
  addDirected(above, p1, p2, 1);
  addDirected(above, p2, p0, 1);
  std::map<DirectedEdge, int> below;
  for (const auto& [edge, m] : above) below[edge] = -m;

  SilhouetteExtractor extractor(adj);
  for (const Method& method : kMethods) {
    for (const glm::vec4 light : {glm::vec4(0.2f, 0.3f, 5.0f, 1.0f), glm::vec4(-3.0f, 4.0f, 0.5f, 1.0f),
                                  glm::vec4(0.1f, 0.2f, 1.0f, 0.0f)}) {
      const Silhouette& s = extractor.extract(light, method.algorithm, method.kernel);
      EXPECT_EQ(s.encoded.size(), 3u) << describe(method);
      EXPECT_EQ(byPosition(adj, s), above) << describe(method) << " light z " << light.z;
    }
    const Silhouette& s = extractor.extract(glm::vec4(0.2f, 0.3f, -5.0f, 1.0f), method.algorithm, method.kernel);
    EXPECT_EQ(byPosition(adj, s), below) << describe(method);
    // In the triangle's plane every method sees exactly zero.
    EXPECT_TRUE(extractor.extract(glm::vec4(4.0f, -2.0f, 0.0f, 1.0f), method.algorithm, method.kernel).encoded.empty())
        << describe(method);
  }
}

TEST(SingleTriangle, MultiplicityDoesNotDependOnWinding) {
  const glm::vec3 p0(0, 0, 0), p1(1, 0, 0), p2(0, 1, 0);
  const EdgeAdjacency ccw = buildAdjacency(test::handScene({p0, p1, p2}, {{0, 1, 2}}));
  const EdgeAdjacency cw = buildAdjacency(test::handScene({p0, p1, p2}, {{0, 2, 1}}));
  const glm::vec4 light(0.2f, 0.3f, 5.0f, 1.0f);
  for (const Method& method : kMethods)
    EXPECT_EQ(byPosition(ccw, extractSilhouette(ccw, light, method.algorithm, method.kernel)),
              byPosition(cw, extractSilhouette(cw, light, method.algorithm, method.kernel)))
        << describe(method);
}

// Closed tetrahedron, faces wound outwards. From outside, the light sees F = 1, 2 or 3 faces and
// the silhouette is the 3, 4 or 3 edges between a seen and an unseen face, each with |m| = 2
// (both of its triangles lie on the same side of the edge's light plane).
TEST(Tetrahedron, SilhouetteMatchesTheFacesTheLightSees) {
  const std::array<glm::vec3, 4> v = {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)};
  const std::vector<glm::uvec3> faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const EdgeAdjacency adj = buildAdjacency(test::handScene({v.begin(), v.end()}, faces));
  SilhouetteExtractor extractor(adj);
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> coordinate(-3.0f, 4.0f);
  std::map<int, int> seenCounts;
  int tested = 0;
  while (tested < 500) {
    const glm::vec4 light(coordinate(rng), coordinate(rng), coordinate(rng), 1.0f);
    // Facing in double; skip lights within 1e-3 of a face plane.
    std::vector<bool> seen;
    bool clear = true;
    for (const glm::uvec3& f : faces) {
      const glm::dvec3 a(v[f.x]), b(v[f.y]), c(v[f.z]);
      const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
      const double d = glm::dot(n, glm::dvec3(light) - a);
      clear = clear && std::abs(d) > 1e-3;
      seen.push_back(d > 0);
    }
    const int seenFaces = static_cast<int>(std::count(seen.begin(), seen.end(), true));
    if (!clear || seenFaces == 0) continue;  // inside
    ++tested;
    ++seenCounts[seenFaces];
    // m(A->B) = sum over faces of facing * (+1 if the outward face runs A->B).
    std::map<DirectedEdge, int> expected;
    for (size_t k = 0; k < faces.size(); ++k)
      for (int j = 0; j < 3; ++j) addDirected(expected, v[faces[k][j]], v[faces[k][(j + 1) % 3]], seen[k] ? 1 : -1);
    std::erase_if(expected, [](const auto& entry) { return entry.second == 0; });
    ASSERT_EQ(expected.size(), seenFaces == 2 ? 4u : 3u);
    for (const auto& [edge, m] : expected) ASSERT_EQ(std::abs(m), 2);

    for (const Method& method : kMethods) {
      const Silhouette& s = extractor.extract(light, method.algorithm, method.kernel);
      EXPECT_EQ(byPosition(adj, s), expected) << describe(method) << " light " << light.x << " " << light.y << " "
                                              << light.z;
      const SilhouetteReport report = analyzeSilhouette(adj, s);
      EXPECT_EQ(report.silhouetteEdges, expected.size());
      EXPECT_EQ(report.sumAbsMultiplicity, 2 * expected.size());
      EXPECT_EQ(report.histogram.size(), report.histogram.count(2) + report.histogram.count(-2));
    }
  }
  EXPECT_EQ(seenCounts.size(), 3u) << "lights must see 1, 2 and 3 faces";
}

// Three triangles A B O_k on the edge A = (0,0,0), B = (0,0,1), O_k at angles 0, 120, 240 degrees
// around it. Triangle k faces a light at angle phi with sign(sin(phi - theta_k)) relative to A->B.
TEST(Fin, NonManifoldEdgeSumsItsThreeTriangles) {
  std::vector<glm::vec3> positions = {glm::vec3(0, 0, 0), glm::vec3(0, 0, 1)};
  const double kPi = std::acos(-1.0);
  std::vector<double> theta;
  for (int k = 0; k < 3; ++k) {
    theta.push_back(2.0 * kPi * k / 3.0);
    positions.emplace_back(static_cast<float>(std::cos(theta[k])), static_cast<float>(std::sin(theta[k])), 0.5f);
  }
  // Windings mixed on purpose: the multiplicity must not depend on them.
  const Scene scene = test::handScene(positions, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  for (const uint32_t maxOpposite : {1u, 2u, 3u}) {
    const EdgeAdjacency adj = buildAdjacency(scene, AdjacencyOptions{maxOpposite});
    SilhouetteExtractor extractor(adj);
    const DirectedEdge fin{point(positions[0]), point(positions[1])};
    for (const double phiDegrees : {30.0, 90.0, 150.0, 200.0, 275.0, 330.0}) {
      const double phi = phiDegrees * kPi / 180.0;
      const glm::vec4 light(static_cast<float>(3 * std::cos(phi)), static_cast<float>(3 * std::sin(phi)), 0.3f, 1.0f);
      int expected = 0;
      for (const double t : theta) expected += std::sin(phi - t) > 0 ? 1 : -1;
      ASSERT_EQ(std::abs(expected), 1);
      for (const Method& method : kMethods) {
        const Silhouette& s = extractor.extract(light, method.algorithm, method.kernel);
        EXPECT_EQ(byPosition(adj, s)[fin], expected)
            << describe(method) << " phi " << phiDegrees << " max-opposite " << maxOpposite;
        EXPECT_EQ(checkConservation(adj, s).violatingVertices, 0u) << describe(method);
      }
    }
  }
}

// Per-edge multiplicity = sum of its instances' multiplicities, whatever the split.
std::vector<int> perEdge(const EdgeAdjacency& adj, const Silhouette& s) {
  std::vector<int> m(adj.edgeCount(), 0);
  for (const uint32_t v : s.encoded)
    m[adj.instanceEdge[decodeInstance(v, s.bitsPerMultiplicity)]] += decodeMultiplicity(v, s.bitsPerMultiplicity);
  return m;
}

TEST(InstanceSplitting, DoesNotChangePerEdgeMultiplicity) {
  test::MissingScenes missing;
  for (const char* name : {"sibenik/sibenik.obj", "stanford-dragon/dragon_vrip_res4.ply", "conference/conference.obj"}) {
    if (!test::sceneAvailable(name)) {
      missing.note(test::sceneSpec(name));
      continue;
    }
    const Scene scene = loadScene(test::sceneSpec(name));
    std::vector<EdgeAdjacency> adjacencies;
    for (const uint32_t maxOpposite : {1u, 2u, 3u, 8u})
      adjacencies.push_back(buildAdjacency(scene, AdjacencyOptions{maxOpposite}));
    ASSERT_GT(adjacencies[0].instanceCount(), adjacencies[1].instanceCount());
    std::vector<std::unique_ptr<SilhouetteExtractor>> extractors;
    for (const EdgeAdjacency& adj : adjacencies) extractors.push_back(std::make_unique<SilhouetteExtractor>(adj));
    test::LightGenerator generator(adjacencies[0], scene.bounds(), 5);
    for (const glm::vec4& light : generator.mixed(2)) {
      for (const Method& method : kMethods) {
        const std::vector<int> split1 =
            perEdge(adjacencies[0], extractors[0]->extract(light, method.algorithm, method.kernel));
        for (size_t k = 1; k < adjacencies.size(); ++k)
          ASSERT_EQ(split1, perEdge(adjacencies[k], extractors[k]->extract(light, method.algorithm, method.kernel)))
              << name << " " << describe(method) << " max-opposite " << adjacencies[k].maxOppositeVertices;
      }
    }
  }
  missing.skipIfAny();
}

TEST(ConservationReport, CountsTheEndsOfAnOpenChain) {
  const glm::vec3 p0(0, 0, 0), p1(1, 0, 0), p2(0, 1, 0);
  const EdgeAdjacency adj = buildAdjacency(test::handScene({p0, p1, p2}, {{0, 1, 2}}));
  Silhouette s = extractSilhouette(adj, glm::vec4(0.2f, 0.3f, 5.0f, 1.0f));
  ASSERT_EQ(s.encoded.size(), 3u);
  s.encoded.erase(s.encoded.begin());  // a path of two edges: its two ends are off by 1
  const ConservationReport r = checkConservation(adj, s);
  EXPECT_EQ(r.violatingVertices, 2u);
  EXPECT_EQ(r.totalImbalance, 2);
}

}  // namespace
}  // namespace sombra
