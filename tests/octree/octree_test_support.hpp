#pragma once
// Shared by the octree tests: scenes, light sets that hit voxel boundaries, and an exact
// comparison of two silhouettes that prints the first difference.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "sombra/octree/build.hpp"
#include "sombra/octree/traversal.hpp"
#include "sombra/scene/load.hpp"
#include "sombra/silhouette/encoding.hpp"
#include "sombra/topology/adjacency.hpp"

namespace sombra::test {

inline std::string scenePath(const std::string& relative) { return std::string(SOMBRA_SCENES_DIR) + "/" + relative; }

struct PreparedScene {
  Scene scene;
  EdgeAdjacency adjacency;
};

inline PreparedScene prepare(const std::string& spec) {
  PreparedScene p{loadScene(spec), {}};
  p.adjacency = buildAdjacency(p.scene);
  return p;
}

inline OctreeParameters parameters(uint32_t depth, float scale,
                                   OctreeCompression compression = OctreeCompression::Bitmask8,
                                   uint32_t smallGroupThreshold = 0) {
  OctreeParameters p;
  p.depth = depth;
  p.scale = scale;
  p.compression = compression;
  p.smallGroupThreshold = smallGroupThreshold;
  return p;
}

// The definition of the ReferenceEdge multiplicity, straight from the adjacency.
inline Silhouette definitionSilhouette(const EdgeAdjacency& adj, const glm::vec4& light) {
  Silhouette s;
  s.bitsPerMultiplicity = bitsPerMultiplicity(adj.maxOppositeVertices);
  for (uint32_t i = 0; i < adj.instanceCount(); ++i) {
    int m = 0;
    for (uint32_t k = adj.instanceFirstOpposite[i]; k < adj.instanceFirstOpposite[i + 1]; ++k)
      m += adj.oppositeOrder[k] * facing(adj.trianglePlanes[adj.oppositeTriangle[k]], light);
    if (m != 0) s.encoded.push_back(encodeEdge(i, m, s.bitsPerMultiplicity));
  }
  return s;
}

inline std::string describe(const glm::vec4& l) {
  return fmt::format("light ({:.9g}, {:.9g}, {:.9g}, {:.9g})", l.x, l.y, l.z, l.w);
}

// Exact equality; on failure reports the light, the sizes and the first differing entry.
inline ::testing::AssertionResult sameSilhouette(const Silhouette& expected, const Silhouette& actual,
                                                 const glm::vec4& light) {
  if (expected.bitsPerMultiplicity != actual.bitsPerMultiplicity)
    return ::testing::AssertionFailure() << describe(light) << ": bits per multiplicity " << expected.bitsPerMultiplicity
                                         << " vs " << actual.bitsPerMultiplicity;
  if (expected.encoded == actual.encoded) return ::testing::AssertionSuccess();
  const uint32_t bpm = expected.bitsPerMultiplicity;
  const auto mismatch = std::mismatch(expected.encoded.begin(), expected.encoded.end(), actual.encoded.begin(),
                                      actual.encoded.end());
  auto text = [&](auto it, const std::vector<uint32_t>& v) {
    return it == v.end() ? std::string("end")
                         : fmt::format("instance {} multiplicity {}", decodeInstance(*it, bpm), decodeMultiplicity(*it, bpm));
  };
  return ::testing::AssertionFailure() << describe(light) << ": expected " << expected.encoded.size()
                                       << " edges, got " << actual.encoded.size() << "; first difference: expected "
                                       << text(mismatch.first, expected.encoded) << ", got "
                                       << text(mismatch.second, actual.encoded);
}

// Uniform random lights in the root box, lights exactly on voxel faces, edges and corners of the
// lowest level (as float, so on or within rounding of the boundary), the root's own corners and
// faces, scene vertices inside the box (lights in triangle planes), lights a hair (1e-7 .. 1e-5 of
// the box) off triangle planes and lights on edges.
inline std::vector<glm::vec4> testLights(const Octree& octree, const EdgeAdjacency& adj, uint32_t randomCount,
                                         uint32_t boundaryCount, uint32_t seed) {
  std::mt19937 rng(seed);
  const glm::dvec3 lo = octree.geometry.rootMin(), hi = octree.geometry.rootMax();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<glm::vec4> lights;
  const auto clampInside = [&](glm::dvec3 p) {
    glm::vec3 f(p);
    for (int a = 0; a < 3; ++a) {
      if (f[a] < lo[a]) f[a] = std::nextafter(f[a], INFINITY);
      if (f[a] > hi[a]) f[a] = std::nextafter(f[a], -INFINITY);
    }
    return glm::vec4(f, 1.0f);
  };
  for (uint32_t i = 0; i < randomCount; ++i)
    lights.push_back(clampInside(lo + glm::dvec3(unit(rng), unit(rng), unit(rng)) * (hi - lo)));
  const uint32_t cells = 1u << octree.geometry.depth();
  std::uniform_int_distribution<uint32_t> cell(0, cells);
  for (uint32_t i = 0; i < boundaryCount; ++i) {
    glm::dvec3 t(unit(rng), unit(rng), unit(rng));
    const uint32_t onGrid = 1 + i % 7;  // a non-empty subset of axes snapped to the grid
    for (int a = 0; a < 3; ++a)
      if (onGrid & (1u << a)) t[a] = static_cast<double>(cell(rng)) / cells;
    lights.push_back(clampInside(lo + t * (hi - lo)));
  }
  for (uint32_t c = 0; c < 8; ++c)
    lights.push_back(clampInside(glm::dvec3((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z)));
  std::uniform_int_distribution<uint32_t> vertex(0, static_cast<uint32_t>(adj.vertices.size() - 1));
  for (uint32_t i = 0; i < boundaryCount / 4 + 1; ++i) {
    const glm::vec4 v(adj.vertices[vertex(rng)], 1.0f);
    if (octree.geometry.lowestVoxel(glm::vec3(v))) lights.push_back(v);
  }
  // A hair off triangle planes (1e-7 .. 1e-5 of the root's size, either side, over the triangle's
  // centroid) and on edges (a point of the segment, as float within rounding of the line).
  const double size = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  std::uniform_int_distribution<uint32_t> triangle(0, static_cast<uint32_t>(adj.sortedTriangles.size() - 1));
  std::uniform_int_distribution<uint32_t> edge(0, adj.edgeCount() - 1);
  for (uint32_t i = 0; i < boundaryCount / 4 + 1; ++i) {
    const glm::uvec3 t = adj.sortedTriangles[triangle(rng)];
    const glm::dvec3 a(adj.vertices[t.x]), b(adj.vertices[t.y]), c(adj.vertices[t.z]);
    const glm::dvec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) == 0.0) continue;
    const double offset = (i % 2 ? -1.0 : 1.0) * size * std::pow(10.0, -7.0 + 2.0 * unit(rng));
    const glm::vec4 hair = glm::vec4(glm::vec3((a + b + c) / 3.0 + glm::normalize(n) * offset), 1.0f);
    if (octree.geometry.lowestVoxel(glm::vec3(hair))) lights.push_back(hair);
    const uint32_t e = edge(rng);
    const glm::vec4 on(glm::vec3(glm::mix(glm::dvec3(adj.vertices[adj.edgeA[e]]), glm::dvec3(adj.vertices[adj.edgeB[e]]),
                                          unit(rng))),
                       1.0f);
    if (octree.geometry.lowestVoxel(glm::vec3(on))) lights.push_back(on);
  }
  return lights;
}

// Every light of testLights() must be covered and give exactly the brute-force silhouette, with
// the scalar and with the SIMD traversal, group by group and window by window, and with the
// threaded one.
inline void expectExact(const PreparedScene& p, const OctreeParameters& params, uint32_t randomCount,
                        uint32_t boundaryCount, uint32_t seed) {
  const Octree octree = buildOctree(p.adjacency, p.scene.bounds(), params);
  const OctreeExtractor scalar(octree, p.adjacency, SilhouetteKernel::Scalar, TraversalOrder::Windows);
  const OctreeExtractor simd(octree, p.adjacency, SilhouetteKernel::Simd, TraversalOrder::Windows);
  const OctreeExtractor scalarGroups(octree, p.adjacency, SilhouetteKernel::Scalar, TraversalOrder::Groups);
  const OctreeExtractor simdGroups(octree, p.adjacency, SilhouetteKernel::Simd, TraversalOrder::Groups);
  const OctreeExtractor threads(octree, p.adjacency, SilhouetteKernel::Threads, TraversalOrder::Groups);
  uint32_t failures = 0;
  for (const glm::vec4& light : testLights(octree, p.adjacency, randomCount, boundaryCount, seed)) {
    ASSERT_TRUE(simd.covers(light)) << describe(light);
    const Silhouette expected =
        extractSilhouette(p.adjacency, light, MultiplicityAlgorithm::ReferenceEdge, SilhouetteKernel::Scalar);
    for (const OctreeExtractor* extractor : {&scalar, &simd, &scalarGroups, &simdGroups, &threads}) {
      const auto same = sameSilhouette(expected, extractor->extract(light), light);
      EXPECT_TRUE(same) << p.scene.name << " depth " << params.depth << " scale " << params.scale << " kernel "
                        << toString(extractor->kernel())
                        << (extractor->order() == TraversalOrder::Windows ? " windows" : " groups");
      if (!same && ++failures >= 5) return;
    }
  }
}

}  // namespace sombra::test
