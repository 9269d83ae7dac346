#include "sombra/silhouette/dump.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "sombra/silhouette/encoding.hpp"
#include "sombra/util/error.hpp"

namespace sombra {

void writeSilhouetteCsv(const EdgeAdjacency& adj, const Silhouette& silhouette, std::ostream& out) {
  fmt::memory_buffer text;
  fmt::format_to(std::back_inserter(text), "x0,y0,z0,x1,y1,z1,multiplicity\n");
  const uint32_t bpm = silhouette.bitsPerMultiplicity;
  for (const uint32_t value : silhouette.encoded) {
    const uint32_t e = adj.instanceEdge[decodeInstance(value, bpm)];
    const glm::vec3& a = adj.vertices[adj.edgeA[e]];
    const glm::vec3& b = adj.vertices[adj.edgeB[e]];
    fmt::format_to(std::back_inserter(text), "{},{},{},{},{},{},{}\n", a.x, a.y, a.z, b.x, b.y, b.z,
                   decodeMultiplicity(value, bpm));
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

void dumpSilhouetteCsv(const EdgeAdjacency& adj, const Silhouette& silhouette, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, std::string("cannot open for writing: ") + std::strerror(errno));
  writeSilhouetteCsv(adj, silhouette, out);
  out.close();
  if (!out) throw InputError(path, "write failed");
}

}  // namespace sombra
