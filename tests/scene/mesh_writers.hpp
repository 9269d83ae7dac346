#pragma once
// Writes a triangle mesh in the formats sombra reads itself (OBJ, PLY ASCII and binary of both
// endiannesses, STL ASCII and binary), for round trips and for seeds of the fuzz test. Text
// coordinates are printed with a printf format such as "%.9g" (exact for float) or "%.6g".
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace sombra::test {

struct TestMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
};

inline std::string formatNumber(const char* format, float value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, static_cast<double>(value));
  return buffer;
}

inline std::string formatPoint(const char* format, const glm::vec3& p) {
  return formatNumber(format, p.x) + " " + formatNumber(format, p.y) + " " + formatNumber(format, p.z);
}

inline std::string writeObj(const TestMesh& mesh, const char* format) {
  std::string out = "# sombra test mesh\n";
  for (const glm::vec3& p : mesh.positions) out += "v " + formatPoint(format, p) + "\n";
  for (const glm::uvec3& t : mesh.triangles)
    out += "f " + std::to_string(t.x + 1) + " " + std::to_string(t.y + 1) + " " + std::to_string(t.z + 1) + "\n";
  return out;
}

inline std::string plyHeader(const TestMesh& mesh, const char* format) {
  return std::string("ply\nformat ") + format + " 1.0\ncomment sombra test mesh\nelement vertex " +
         std::to_string(mesh.positions.size()) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(mesh.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

inline std::string writePlyAscii(const TestMesh& mesh, const char* format) {
  std::string out = plyHeader(mesh, "ascii");
  for (const glm::vec3& p : mesh.positions) out += formatPoint(format, p) + "\n";
  for (const glm::uvec3& t : mesh.triangles)
    out += "3 " + std::to_string(t.x) + " " + std::to_string(t.y) + " " + std::to_string(t.z) + "\n";
  return out;
}

// Appends the bytes of a 4-byte value in the wanted byte order.
inline void putWord(std::string& out, uint32_t bits, bool bigEndian) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>(bits >> (bigEndian ? 24 - 8 * i : 8 * i));
}

inline std::string writePlyBinary(const TestMesh& mesh, bool bigEndian) {
  std::string out = plyHeader(mesh, bigEndian ? "binary_big_endian" : "binary_little_endian");
  for (const glm::vec3& p : mesh.positions)
    for (int k = 0; k < 3; ++k) putWord(out, std::bit_cast<uint32_t>(p[k]), bigEndian);
  for (const glm::uvec3& t : mesh.triangles) {
    out += '\3';
    for (int k = 0; k < 3; ++k) putWord(out, t[k], bigEndian);
  }
  return out;
}

inline std::string writeStlAscii(const TestMesh& mesh, const char* format) {
  std::string out = "solid test\n";
  for (const glm::uvec3& t : mesh.triangles) {
    out += " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) out += "   vertex " + formatPoint(format, mesh.positions[t[k]]) + "\n";
    out += "  endloop\n endfacet\n";
  }
  return out + "endsolid test\n";
}

inline std::string writeStlBinary(const TestMesh& mesh) {
  std::string out(80, ' ');
  out.replace(0, 18, "sombra test binary");
  putWord(out, static_cast<uint32_t>(mesh.triangles.size()), false);
  for (const glm::uvec3& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) putWord(out, 0, false);  // normal
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) putWord(out, std::bit_cast<uint32_t>(mesh.positions[t[c]][k]), false);
    out += std::string(2, '\0');  // attribute bytes
  }
  return out;
}

}  // namespace sombra::test
