#pragma once
// CSV dump of a silhouette for plotting and diffing: header x0,y0,z0,x1,y1,z1,multiplicity, one
// line per silhouette instance, (x0, y0, z0) = vertex A, (x1, y1, z1) = vertex B, multiplicity of
// A->B; floats in the shortest form that reads back to the same float.
#include <ostream>
#include <string>

#include "sombra/silhouette/silhouette.hpp"

namespace sombra {

void writeSilhouetteCsv(const EdgeAdjacency& adjacency, const Silhouette& silhouette, std::ostream& out);

// Throws InputError(path, ...) if the file cannot be written.
void dumpSilhouetteCsv(const EdgeAdjacency& adjacency, const Silhouette& silhouette, const std::string& path);

}  // namespace sombra
