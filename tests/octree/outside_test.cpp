// The outside hierarchy: for point lights outside the root box (near, far, huge, on face, cell and
// band boundaries, in triangle planes) and directional lights (any magnitude, on cell boundaries),
// traversal equals brute-force ReferenceEdge extraction exactly, and it reads fewer edges.
#include <filesystem>

#include "octree/octree_test_support.hpp"

namespace sombra {
namespace {

OctreeParameters withOutside(uint32_t depth, float scale, uint32_t outsideDepth, float far) {
  OctreeParameters p = test::parameters(depth, scale);
  p.outsideDepth = outsideDepth;
  p.outsideFar = far;
  return p;
}

// Box coordinates q (outside_geometry.hpp) of lights to test: random faces, directions and
// distances, with u, v snapped to cell boundaries and r to band radii part of the time.
std::vector<glm::dvec3> outsideDirections(const OutsideGeometry& g, uint32_t count, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<uint32_t> face(0, 5), grid(0, 1u << g.depth());
  std::vector<glm::dvec3> q;
  for (uint32_t i = 0; i < count; ++i) {
    const uint32_t f = face(rng), axis = f / 2;
    glm::dvec3 d;
    d[axis] = f % 2 ? 1.0 : -1.0;
    for (uint32_t k = 1; k < 3; ++k) {
      const bool snap = (i >> k) & 1;
      d[(axis + k) % 3] = snap ? -1.0 + 2.0 * grid(rng) / (1u << g.depth()) : unit(rng);
    }
    q.push_back(d);
  }
  return q;
}

std::vector<glm::vec4> outsideLights(const Octree& octree, const EdgeAdjacency& adj, uint32_t count, uint32_t seed) {
  const OutsideGeometry& g = octree.outside.geometry;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<glm::vec4> lights;
  const auto world = [&](const glm::dvec3& q) { return glm::vec3(g.center() + g.half() * q); };
  const std::vector<glm::dvec3> directions = outsideDirections(g, count, rng);
  const uint32_t bands = 1u << g.depth();
  for (uint32_t i = 0; i < count; ++i) {
    const glm::dvec3& d = directions[i];
    double r;
    switch (i % 5) {
      case 0: r = 1.0 + 0.5 * unit(rng); break;                         // near the box
      case 1: r = std::pow(g.far(), 1.5 * unit(rng)); break;            // all bands, some beyond far
      case 2: r = std::pow(g.far(), static_cast<double>(i % bands) / (bands - 1)); break;  // on band radii
      case 3: r = std::pow(10.0, 3.0 + 15.0 * unit(rng)); break;        // far to huge (up to 1e18)
      default: r = 1.0; break;                                          // on the box surface
    }
    glm::vec3 p = world(d * std::max(r, 1.0));
    // Just outside the closed root box where rounding put it on or inside.
    if (octree.geometry.lowestVoxel(p)) {
      const uint32_t axis = std::abs(d.x) == 1.0 ? 0 : std::abs(d.y) == 1.0 ? 1 : 2;
      p[axis] = std::nextafter(static_cast<float>(d[axis] > 0 ? octree.geometry.rootMax()[axis] : octree.geometry.rootMin()[axis]),
                               d[axis] > 0 ? INFINITY : -INFINITY);
    }
    lights.emplace_back(p, 1.0f);
    // Directional lights of magnitudes from 1e-6 to 1e6 in the same direction.
    const double scale = std::pow(10.0, -6.0 + 12.0 * unit(rng));
    lights.emplace_back(glm::vec3(g.half() * d * scale), 0.0f);
  }
  for (const glm::vec4 axisLight : {glm::vec4(1, 0, 0, 0), glm::vec4(0, -1, 0, 0), glm::vec4(0, 0, 3, 0),
                                    glm::vec4(1, 1, 1, 0), glm::vec4(-1, 1, 0, 0), glm::vec4(1e18f, -1e18f, 1e18f, 0)})
    lights.push_back(axisLight);
  // Points in triangle planes outside the box: an edge of a triangle extended far beyond it.
  std::uniform_int_distribution<uint32_t> triangle(0, static_cast<uint32_t>(adj.sortedTriangles.size() - 1));
  for (uint32_t i = 0; i < count / 8 + 1; ++i) {
    const glm::uvec3 t = adj.sortedTriangles[triangle(rng)];
    const glm::dvec3 a(adj.vertices[t.x]), b(adj.vertices[t.y]);
    const glm::dvec3 size = octree.geometry.rootMax() - octree.geometry.rootMin();
    const double length = glm::length(b - a);
    if (length == 0.0) continue;
    const glm::vec3 p(a + (b - a) * (glm::length(size) / length * (1.5 + 20.0 * unit(rng))));
    if (!octree.geometry.lowestVoxel(p)) lights.emplace_back(p, 1.0f);
    lights.emplace_back(glm::vec3(b - a), 0.0f);  // directional, parallel to the triangle
  }
  return lights;
}

// fewerTests: also expect far fewer PE tests than the brute force's instance count (the hierarchy
// is worth having; not so for tiny scenes in coarse cells).
void expectExactOutside(const test::PreparedScene& p, const OctreeParameters& params, uint32_t count, uint32_t seed,
                        bool fewerTests = true) {
  const Octree octree = buildOctree(p.adjacency, p.scene.bounds(), params);
  const OctreeExtractor extractor(octree, p.adjacency);
  uint32_t failures = 0;
  uint64_t read = 0, lights = 0;
  for (const glm::vec4& light : outsideLights(octree, p.adjacency, count, seed)) {
    ASSERT_TRUE(extractor.coversOutside(light)) << test::describe(light);
    ASSERT_FALSE(extractor.covers(light)) << test::describe(light);
    const Silhouette expected =
        extractSilhouette(p.adjacency, light, MultiplicityAlgorithm::ReferenceEdge, SilhouetteKernel::Scalar);
    TraversalCounts counts;
    const auto same = test::sameSilhouette(expected, extractor.extract(light, &counts), light);
    EXPECT_TRUE(same) << p.scene.name << " outside depth " << params.outsideDepth;
    if (!same && ++failures >= 5) return;
    read += counts.potential;
    ++lights;
  }
  if (fewerTests) {
    EXPECT_LT(read, lights * octree.instanceCount / 2) << p.scene.name;
  }
}

TEST(OctreeOutside, DefaultScene) { expectExactOutside(test::prepare("default"), withOutside(2, 1.0f, 3, 16.0f), 1500, 21); }

TEST(OctreeOutside, RandomSpheres) {
  expectExactOutside(test::prepare("random-spheres:6:segments=8"), withOutside(2, 1.2f, 3, 64.0f), 1500, 22);
}

TEST(OctreeOutside, CubeEdgeShallow) {
  expectExactOutside(test::prepare("cube-edge"), withOutside(1, 1.0f, 1, 2.0f), 800, 23, false);
}

TEST(OctreeOutside, CubeEdgeDeep) { expectExactOutside(test::prepare("cube-edge"), withOutside(2, 2.0f, 4, 1000.0f), 800, 24); }

class OutsideRealScene : public ::testing::TestWithParam<std::tuple<const char*, uint32_t, uint32_t>> {};

TEST_P(OutsideRealScene, MatchesBruteForce) {
  const auto [file, outsideDepth, lights] = GetParam();
  const std::string path = test::scenePath(file);
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  expectExactOutside(test::prepare(path), withOutside(2, 1.0f, outsideDepth, 16.0f), lights, 25);
}

INSTANTIATE_TEST_SUITE_P(Scenes, OutsideRealScene,
                         ::testing::Values(std::make_tuple("utah-teapot/teapot.obj", 3u, 1500u),
                                           std::make_tuple("stanford-bunny/npm-bunny-converted.obj", 3u, 600u)));

TEST(OctreeOutside, WithoutItOutsideLightsUseBruteForce) {
  const auto p = test::prepare("default");
  const Octree octree = buildOctree(p.adjacency, p.scene.bounds(), test::parameters(2, 1.0f));
  const OctreeExtractor extractor(octree, p.adjacency);
  for (const glm::vec4 light : {glm::vec4(100.0f, 3.0f, 2.0f, 1.0f), glm::vec4(0.3f, 1.0f, 0.2f, 0.0f)}) {
    EXPECT_FALSE(extractor.coversOutside(light)) << test::describe(light);
    EXPECT_TRUE(test::sameSilhouette(test::definitionSilhouette(p.adjacency, light), extractor.extract(light), light));
  }
}

TEST(OctreeOutside, LightsItLeavesToBruteForce) {
  const auto p = test::prepare("default");
  const Octree octree = buildOctree(p.adjacency, p.scene.bounds(), withOutside(2, 1.0f, 2, 16.0f));
  const OctreeExtractor extractor(octree, p.adjacency);
  const glm::vec4 inside(glm::vec3(octree.outside.geometry.center()), 1.0f);
  EXPECT_TRUE(extractor.covers(inside));
  EXPECT_FALSE(extractor.coversOutside(inside));
  for (const glm::vec4 light : {glm::vec4(0.0f, 0.0f, 0.0f, 0.0f), glm::vec4(1e-20f, 0.0f, 0.0f, 0.0f),
                                glm::vec4(1e30f, 0.0f, 0.0f, 1.0f), glm::vec4(4.0f, 5.0f, 6.0f, 2.0f),
                                glm::vec4(0.0f, 1e20f, 0.0f, 0.0f)}) {
    EXPECT_FALSE(extractor.coversOutside(light)) << test::describe(light);
    EXPECT_TRUE(test::sameSilhouette(test::definitionSilhouette(p.adjacency, light), extractor.extract(light), light));
  }
}

}  // namespace
}  // namespace sombra
