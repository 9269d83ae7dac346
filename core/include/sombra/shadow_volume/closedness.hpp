#pragma once
// Whether shadow-volume triangles bound a volume: a closed oriented surface uses every directed
// edge as often as its reverse. Corners are compared by their exact bits, as the GPU sees them.
#include <cstdint>

#include "sombra/shadow_volume/geometry.hpp"

namespace sombra {

// Sum over undirected edges {u, v} (u != v) of |uses of u->v - uses of v->u| across sides, light
// caps and dark caps together; 0 for a closed surface. Edges from a corner to itself (collapsed
// triangles) are their own reverse and never count.
uint64_t countUnmatchedEdges(const ShadowVolumeGeometry& volume);

}  // namespace sombra
