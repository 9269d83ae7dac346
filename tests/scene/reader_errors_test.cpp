// Malformed OBJ, PLY and STL files stop with an InputError naming the file, the line (text) or
// byte offset (binary) and the problem.
#include <gtest/gtest.h>

#include <bit>
#include <limits>
#include <string>

#include "scene/mesh_writers.hpp"
#include "scene/scene_test_support.hpp"
#include "sombra/scene/import.hpp"

namespace sombra {
namespace {

using test::expectContains;
using test::TempDir;
using test::TestMesh;

// The message of importing `content` as file `name`, which must contain every one of `parts`.
void expectError(const std::string& name, const std::string& content, std::initializer_list<std::string> parts) {
  const TempDir dir;
  const std::string path = dir.write(name, content);
  const std::string message = test::inputErrorMessage([&] { importScene(path); });
  expectContains(message, path + ": ");
  for (const std::string& part : parts) expectContains(message, part);
}

TestMesh quad() { return {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}}; }

const char* const kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

TEST(ObjErrors, IndexOutOfRangeNamesTheLine) {
  expectError("range.obj", std::string(kTriangle) + "f 1 2 3\nf 1 2 4\n",
              {"line 5: ", "index 4 out of range", "3 vertices"});
  expectError("negative.obj", std::string(kTriangle) + "f -1 -2 -4\n", {"line 4: ", "index -4 out of range"});
  expectError("zero.obj", std::string(kTriangle) + "f 0 1 2\n", {"line 4: ", "vertex index 0"});
}

TEST(ObjErrors, MalformedNumbersNameTheLine) {
  expectError("word.obj", "v 0 0 0\nv 1 zero 0\n", {"line 2: ", "vertex 1", "'zero' is not a number"});
  expectError("short.obj", "v 0 0\n", {"line 1: ", "fewer than 3 coordinates"});
  expectError("nan.obj", "v 0 0 0\nv 1 0 0\n\nv 0 NaN 0\n", {"line 4: ", "vertex 2 is not finite"});
  expectError("huge.obj", "v 1e39 0 0\n", {"line 1: ", "not finite"});
  expectError("corner.obj", std::string(kTriangle) + "f 1 2 x/1\n", {"line 4: ", "'x/1' is not an index"});
}

TEST(ObjErrors, MalformedMaterialNamesTheMtlFile) {
  const TempDir dir;
  const std::string mtl = dir.write("bad.mtl", "newmtl red\nKd 1 red 0\n");
  const std::string obj = dir.write("uses.obj", "mtllib bad.mtl\n" + std::string(kTriangle) + "usemtl red\nf 1 2 3\n");
  const std::string message = test::inputErrorMessage([&] { importScene(obj); });
  expectContains(message, mtl + ": line 2: ");
}

TEST(PlyErrors, HeaderProblemsNameTheHeaderLine) {
  expectError("magic.ply", "plx\n", {"line 1 of the PLY header", "'ply'"});
  expectError("format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n", {"line 2 ", "unknown format"});
  expectError("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n",
              {"line 4 ", "unknown property type 'float128'"});
  expectError("truncated.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n",
              {"ends (at byte 55) before end_header"});
  expectError("noxyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n",
              {"lacks one of the scalar properties x, y, z"});
}

TEST(PlyErrors, AsciiProblemsNameTheLine) {
  const std::string header = test::plyHeader(quad(), "ascii");  // 10 lines
  expectError("range.ply", header + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 4\n",
              {"line 16: ", "face 1 vertex index 4 out of range (4 vertices)"});
  expectError("nan.ply", header + "0 0 0\n1 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n3 0 2 3\n",
              {"line 13: ", "vertex 2 coordinate y is not finite"});
  expectError("word.ply", header + "0 0 0\n1 0 x\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n",
              {"line 12: ", "'x' is not a number"});
  expectError("few.ply", header + "0 0 0\n1 0 0\n",
              {"line 11: ", "'vertex' declares 4 items, more than the rest of the file holds"});
  expectError("short.ply", header + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2\n", {"data ends early"});
}

TEST(PlyErrors, BinaryProblemsNameTheByte) {
  const TestMesh mesh = quad();
  const std::string header = test::plyHeader(mesh, "binary_little_endian");
  const std::string good = test::writePlyBinary(mesh, false);
  const size_t faces = header.size() + 4 * 12;
  expectError(
      "truncated.ply", good.substr(0, good.size() - 3),
      {"byte " + std::to_string(faces + 13) + ": ", "face 1 list 'vertex_indices' has 3 items, more than the rest"});
  std::string nan = good;
  const uint32_t bits = std::bit_cast<uint32_t>(std::numeric_limits<float>::quiet_NaN());
  nan.replace(header.size() + 12 + 4, 4, reinterpret_cast<const char*>(&bits), 4);
  expectError("nan.ply", nan,
              {"byte " + std::to_string(header.size() + 16) + ": ", "vertex 1 coordinate y is not finite"});
  std::string range = good;
  range[faces + 13 + 5] = 9;  // face 1 (after 13 bytes of face 0), low byte of its second index
  expectError("range.ply", range,
              {"byte " + std::to_string(faces + 13 + 5) + ": ", "face 1 vertex index 9 out of range"});
  std::string count = good;
  count[faces] = char(200);  // a 200-corner face in a file far too short for it
  expectError("count.ply", count,
              {"byte " + std::to_string(faces) + ": ", "200 items, more than the rest of the file holds"});
}

TEST(PlyErrors, CountsLargerThanTheFileAreRefusedBeforeReading) {
  expectError("big.ply",
              "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nproperty float "
              "y\nproperty float z\nend_header\n",
              {"4000000000 items, more than the rest of the file holds"});
  expectError("bigger.ply",
              "ply\nformat ascii 1.0\nelement vertex 5000000000\nproperty float x\nproperty float y\nproperty float "
              "z\nend_header\n",
              {"more than 2^32 - 1"});
}

TEST(StlErrors, BinaryNaNNamesTheByte) {
  std::string stl = test::writeStlBinary(quad());
  const uint32_t bits = std::bit_cast<uint32_t>(std::numeric_limits<float>::infinity());
  const size_t at = 84 + 50 + 12 + 12 * 2 + 8;  // facet 1, vertex 2, z
  stl.replace(at, 4, reinterpret_cast<const char*>(&bits), 4);
  expectError("inf.stl", stl, {"byte " + std::to_string(at) + ": ", "facet 1 vertex 2 is not finite"});
}

TEST(StlErrors, AsciiProblemsNameTheLine) {
  const std::string stl = test::writeStlAscii(quad(), "%.9g");
  expectError("truncated.stl", stl.substr(0, stl.find("endloop")), {"line 7: ", "the file ends where 'endloop'"});
  std::string word = stl;
  word.replace(word.find("vertex 1"), 8, "vertex q");
  expectError("word.stl", word, {"line 5: ", "'q' is not a number"});
  expectError("two.stl",
              "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n",
              {"line 6: ", "facet with 2 vertices"});
}

TEST(StlErrors, NeitherBinaryNorAscii) {
  expectError("odd.stl", std::string(90, 'x'), {"neither binary STL (size 90", "nor ASCII STL"});
}

TEST(ReaderErrors, FilesWithoutTrianglesSaySo) {
  expectError("points.obj", kTriangle, {"no triangles"});
  expectError("lines.obj", std::string(kTriangle) + "f 1 2\nl 1 2 3\n", {"no triangles"});
  expectError("cloud.ply",
              "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float "
              "z\nend_header\n0 0 0\n",
              {"no triangles"});
  expectError("empty.stl", std::string(80, ' ') + std::string(4, '\0'), {"no triangles"});
}

}  // namespace
}  // namespace sombra
