// The CSV dump: header, one line per silhouette instance, floats that read back exactly.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>

#include "silhouette/test_support.hpp"
#include "sombra/silhouette/dump.hpp"
#include "sombra/silhouette/encoding.hpp"
#include "sombra/silhouette/extractor.hpp"
#include "sombra/util/error.hpp"

namespace sombra {
namespace {

TEST(SilhouetteDump, LinesReadBackToTheSilhouette) {
  const test::LoadedScene s = test::loadWithAdjacency("spheres:2x2:segments=12");
  const Silhouette silhouette = extractSilhouette(s.adjacency, glm::vec4(0.3f, 10.1f, 0.7f, 1.0f));
  ASSERT_FALSE(silhouette.encoded.empty());
  std::stringstream csv;
  writeSilhouetteCsv(s.adjacency, silhouette, csv);

  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, "x0,y0,z0,x1,y1,z1,multiplicity");
  const uint32_t bpm = silhouette.bitsPerMultiplicity;
  for (const uint32_t value : silhouette.encoded) {
    ASSERT_TRUE(std::getline(csv, line));
    std::stringstream fields(line);
    std::string field;
    std::vector<std::string> f;
    while (std::getline(fields, field, ',')) f.push_back(field);
    ASSERT_EQ(f.size(), 7u) << line;
    const uint32_t e = s.adjacency.instanceEdge[decodeInstance(value, bpm)];
    const glm::vec3 a = s.adjacency.vertices[s.adjacency.edgeA[e]], b = s.adjacency.vertices[s.adjacency.edgeB[e]];
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(std::strtof(f[c].c_str(), nullptr), a[c]) << line;
      EXPECT_EQ(std::strtof(f[3 + c].c_str(), nullptr), b[c]) << line;
    }
    EXPECT_EQ(std::atoi(f[6].c_str()), decodeMultiplicity(value, bpm)) << line;
  }
  EXPECT_FALSE(std::getline(csv, line)) << "extra line: " << line;
}

TEST(SilhouetteDump, UnwritablePathIsAnInputError) {
  const EdgeAdjacency adj = buildAdjacency(test::handScene({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}));
  const Silhouette s = extractSilhouette(adj, glm::vec4(0, 0, 1, 1));
  EXPECT_THROW(dumpSilhouetteCsv(adj, s, "/nonexistent-dir/silhouette.csv"), InputError);
}

}  // namespace
}  // namespace sombra
