// Coordinates written by a tool come back bit for bit: a binary float as stored, a decimal as the
// correctly rounded float of that decimal (strtof, an implementation independent of the readers'
// from_chars), however many digits were written.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "scene/mesh_writers.hpp"
#include "scene/scene_test_support.hpp"
#include "sombra/scene/import.hpp"

namespace sombra {
namespace {

using test::TempDir;
using test::TestMesh;

enum class Format { Obj, PlyAscii, PlyLittle, PlyBig, StlAscii, StlBinary };

struct Case {
  Format format;
  const char* printf;  // for text formats; nullptr for binary ones
  const char* name;
};

std::ostream& operator<<(std::ostream& out, const Case& c) { return out << c.name; }

// Finite floats of every magnitude (random bit patterns, subnormals and zeros of both signs
// included), ordinary coordinates, and values known to be misread by parsers that are not
// correctly rounded (Blender's 1.325265, read by Assimp 5.2 as 1.3252649).
std::vector<float> testValues() {
  std::mt19937 rng(17);
  std::vector<float> values{0.0f, -0.0f, 1.325265f, 0.1f, -99696100.0f, 1e-45f, 3.40282347e38f, 1.17549435e-38f};
  while (values.size() < 3000) {
    const float bits = std::bit_cast<float>(static_cast<uint32_t>(rng()));
    if (std::isfinite(bits)) values.push_back(bits);
    values.push_back(std::uniform_real_distribution<float>(-1000.0f, 1000.0f)(rng));
  }
  values.resize(3000);
  return values;
}

TestMesh meshOf(const std::vector<float>& values) {
  TestMesh mesh;
  for (size_t i = 0; i + 2 < values.size(); i += 3)
    mesh.positions.emplace_back(values[i], values[i + 1], values[i + 2]);
  for (uint32_t v = 0; v + 2 < mesh.positions.size(); v += 3) mesh.triangles.emplace_back(v, v + 1, v + 2);
  return mesh;
}

std::string write(const TestMesh& mesh, const Case& c) {
  switch (c.format) {
    case Format::Obj:
      return test::writeObj(mesh, c.printf);
    case Format::PlyAscii:
      return test::writePlyAscii(mesh, c.printf);
    case Format::PlyLittle:
      return test::writePlyBinary(mesh, false);
    case Format::PlyBig:
      return test::writePlyBinary(mesh, true);
    case Format::StlAscii:
      return test::writeStlAscii(mesh, c.printf);
    case Format::StlBinary:
      return test::writeStlBinary(mesh);
  }
  return {};
}

const char* extension(Format format) {
  return format == Format::Obj ? ".obj" : format == Format::StlAscii || format == Format::StlBinary ? ".stl" : ".ply";
}

// The float the file holds for `value`: itself in binary, strtof of its printed decimal in text.
float expected(float value, const Case& c) {
  if (c.printf == nullptr) return value;
  return std::strtof(test::formatNumber(c.printf, value).c_str(), nullptr);
}

class RoundTrip : public testing::TestWithParam<Case> {};

TEST_P(RoundTrip, EveryCoordinateIsBitIdentical) {
  const Case& c = GetParam();
  const TestMesh mesh = meshOf(testValues());
  const TempDir dir;
  const Scene scene = importScene(dir.write(std::string("mesh") + extension(c.format), write(mesh, c)));
  ASSERT_EQ(scene.triangles.size(), mesh.triangles.size());
  // STL stores three corners per facet, the others each vertex once: compare corner by corner.
  uint64_t differing = 0;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int corner = 0; corner < 3; ++corner) {
      const glm::vec3 got = scene.positions[scene.triangles[t][corner]];
      const glm::vec3 written = mesh.positions[mesh.triangles[t][corner]];
      for (int k = 0; k < 3; ++k) {
        const float want = expected(written[k], c);
        if (std::bit_cast<uint32_t>(got[k]) != std::bit_cast<uint32_t>(want)) {
          if (++differing <= 5)
            ADD_FAILURE() << "triangle " << t << " corner " << corner << ": wrote "
                          << (c.printf ? test::formatNumber(c.printf, written[k]) : test::formatNumber("%.9g", want))
                          << ", read " << test::formatNumber("%.9g", got[k]) << " instead of "
                          << test::formatNumber("%.9g", want);
        }
      }
    }
  }
  EXPECT_EQ(differing, 0u);
}

INSTANTIATE_TEST_SUITE_P(Readers, RoundTrip,
                         testing::Values(Case{Format::Obj, "%.9g", "obj_9_digits"},
                                         Case{Format::Obj, "%.6g", "obj_6_digits"},
                                         Case{Format::Obj, "%.8e", "obj_9_digits_exponent"},
                                         Case{Format::PlyAscii, "%.9g", "ply_ascii_9_digits"},
                                         Case{Format::PlyAscii, "%.6g", "ply_ascii_6_digits"},
                                         Case{Format::PlyLittle, nullptr, "ply_binary_little_endian"},
                                         Case{Format::PlyBig, nullptr, "ply_binary_big_endian"},
                                         Case{Format::StlAscii, "%.9g", "stl_ascii_9_digits"},
                                         Case{Format::StlAscii, "%.6g", "stl_ascii_6_digits"},
                                         Case{Format::StlBinary, nullptr, "stl_binary"}),
                         [](const testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

TEST(RoundTrip, BlenderDecimalIsTheNearestFloat) {
  const TempDir dir;
  const Scene scene = importScene(dir.write("blender.obj", "v 1.325265 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n"));
  EXPECT_EQ(std::bit_cast<uint32_t>(scene.positions[0].x), 0x3fa9a249u);  // 1.32526505, not 1.3252649 (0x3fa9a248)
}

// Written without leading digit, with '+' and with exponents, as some exporters do.
TEST(RoundTrip, AcceptsEveryDecimalSpelling) {
  const TempDir dir;
  const Scene scene = importScene(dir.write("spellings.obj", "v +.5 -.25e1 1E+2\nv 5. -0 +1e-3\nv 0 0 1\nf 1 2 3\n"));
  EXPECT_EQ(scene.positions[0], glm::vec3(0.5f, -2.5f, 100.0f));
  EXPECT_EQ(scene.positions[1], glm::vec3(5.0f, -0.0f, 0.001f));
  EXPECT_TRUE(std::signbit(scene.positions[1].y));
}

}  // namespace
}  // namespace sombra
