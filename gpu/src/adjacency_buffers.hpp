#pragma once
// The reference-edge adjacency on the GPU, in the layouts every silhouette shader reads.
#include <cstdint>

#include "context.hpp"
#include "sombra/topology/adjacency.hpp"

namespace sombra::gpu {

struct AdjacencyBuffers {
  // Uploads `adjacency` (waits for the copies).
  AdjacencyBuffers(const Context& context, const EdgeAdjacency& adjacency);

  // Where `adjacency` (of the same scene, its positions moved) has this one's counts, writes it
  // into these buffers in place (waits) and returns true: every buffer and descriptor made over
  // them stays valid. Else changes nothing and returns false.
  bool rewrite(const Context& context, const EdgeAdjacency& adjacency);

  uint32_t instanceCount = 0;
  uint32_t triangleCount = 0;
  uint32_t oppositeCount = 0;
  uint32_t vertexCount = 0;  // welded vertices
  Buffer instances;  // uvec4 per edge instance: A, B, first opposite, opposite count
  Buffer opposites;  // ivec2 per opposite vertex: adjacent triangle, order sign (oppositeOrder)
  Buffer planes;     // vec4 per triangle: trianglePlanes
  Buffer vertices;   // vec4 per welded vertex, w = 1
  Buffer sorted;     // uvec4 per triangle: sortedTriangles (P0 < P1 < P2), w unused

  uint64_t bytes() const {
    return instances.size + opposites.size + planes.size + vertices.size + sorted.size;
  }
};

}  // namespace sombra::gpu
