// The same mesh written as OBJ, ASCII PLY, binary PLY of both endiannesses and STL (ASCII, binary)
// reads into the same welded topology and the same silhouettes, whatever each format stores (STL
// repeats every vertex per facet).
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "scene/mesh_writers.hpp"
#include "scene/scene_test_support.hpp"
#include "sombra/scene/import.hpp"
#include "sombra/scene/procedural.hpp"
#include "sombra/silhouette/dump.hpp"
#include "sombra/topology/analyze.hpp"
#include "test_support.hpp"

namespace sombra {
namespace {

// A non-manifold, open test mesh: the demo scene's spheres, fin and open box with the ground.
test::TestMesh sourceMesh() {
  const Scene scene = makeProceduralScene("default");
  return {scene.positions, scene.triangles};
}

struct Read {
  std::string format;
  Scene scene;
};

std::vector<Read> readEveryFormat(const test::TempDir& dir, const test::TestMesh& mesh) {
  return {{"obj", importScene(dir.write("m.obj", test::writeObj(mesh, "%.9g")))},
          {"ply ascii", importScene(dir.write("a.ply", test::writePlyAscii(mesh, "%.9g")))},
          {"ply little endian", importScene(dir.write("l.ply", test::writePlyBinary(mesh, false)))},
          {"ply big endian", importScene(dir.write("b.ply", test::writePlyBinary(mesh, true)))},
          {"stl ascii", importScene(dir.write("a.stl", test::writeStlAscii(mesh, "%.9g")))},
          {"stl binary", importScene(dir.write("b.stl", test::writeStlBinary(mesh)))}};
}

// The silhouette as sorted CSV lines, independent of vertex and edge numbering.
std::vector<std::string> silhouetteLines(const EdgeAdjacency& adjacency, const glm::vec4& light) {
  std::ostringstream csv;
  writeSilhouetteCsv(adjacency, extractSilhouette(adjacency, light), csv);
  std::vector<std::string> lines;
  std::istringstream in(csv.str());
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::sort(lines.begin(), lines.end());
  return lines;
}

TEST(ReaderFormats, SameMeshGivesTheSameTopologyAndSilhouettes) {
  const test::TestMesh mesh = sourceMesh();
  const test::TempDir dir;
  const std::vector<Read> reads = readEveryFormat(dir, mesh);
  const Scene& reference = reads.front().scene;
  const EdgeAdjacency referenceAdjacency = buildAdjacency(reference);
  const TopologyReport expected = analyzeTopology(reference, referenceAdjacency);
  ASSERT_EQ(expected.triangles, mesh.triangles.size());
  ASSERT_GT(expected.nonManifoldEdges, 0u);
  ASSERT_GT(expected.boundaryEdges, 0u);

  test::LightGenerator lights(referenceAdjacency, reference.bounds(), 17);
  std::vector<glm::vec4> probe{reference.light};
  for (int i = 0; i < 8; ++i) probe.push_back(lights.randomPoint());
  probe.push_back(lights.randomDirectional());
  std::vector<std::vector<std::string>> silhouettes;
  for (const glm::vec4& light : probe) silhouettes.push_back(silhouetteLines(referenceAdjacency, light));
  ASSERT_GT(silhouettes.front().size(), 1u);

  for (const Read& read : reads) {
    SCOPED_TRACE(read.format);
    // Each triangle's corners are the source's corners, in order.
    ASSERT_EQ(read.scene.triangles.size(), mesh.triangles.size());
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k)
        ASSERT_EQ(read.scene.positions[read.scene.triangles[t][k]], mesh.positions[mesh.triangles[t][k]]) << t;
    const EdgeAdjacency adjacency = buildAdjacency(read.scene);
    const TopologyReport r = analyzeTopology(read.scene, adjacency);
    EXPECT_EQ(r.weldedVertices, expected.weldedVertices);
    EXPECT_EQ(r.uniqueEdges, expected.uniqueEdges);
    EXPECT_EQ(r.boundaryEdges, expected.boundaryEdges);
    EXPECT_EQ(r.manifoldEdges, expected.manifoldEdges);
    EXPECT_EQ(r.nonManifoldEdges, expected.nonManifoldEdges);
    EXPECT_EQ(r.degenerateTriangles, expected.degenerateTriangles);
    EXPECT_EQ(r.sameWindingEdges, expected.sameWindingEdges);
    EXPECT_EQ(read.scene.light, reference.light);
    for (size_t l = 0; l < probe.size(); ++l)
      EXPECT_EQ(silhouetteLines(adjacency, probe[l]), silhouettes[l]) << "light " << l;
  }
}

}  // namespace
}  // namespace sombra
