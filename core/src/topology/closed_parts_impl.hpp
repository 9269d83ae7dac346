#pragma once
// What ClosedParts keeps between its analysis (closed_parts.cpp) and its per-light decisions
// (closed_parts_light.cpp).
#include <cstdint>
#include <memory>
#include <vector>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <glm/glm.hpp>

#include "sombra/topology/closed_parts.hpp"

namespace sombra {

using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<ExactKernel::Point_3>;
using ExactSide = CGAL::Side_of_triangle_mesh<ExactMesh, ExactKernel>;

// An eligible part's surface with exact coordinates, for the side of a light.
struct ExactSurface {
  ExactMesh mesh;
  std::unique_ptr<ExactSide> side;  // refers to `mesh`
};

struct ClosedParts::Impl {
  std::vector<glm::vec3> positions;  // the scene's
  std::vector<glm::uvec3> triangles;
  std::vector<ClosedPart> parts;
  std::vector<uint32_t> partOf;
  std::vector<std::unique_ptr<ExactSurface>> surfaces;  // per part, null unless eligible

  // What `light` needs of part `part`; fills facing[i] with the exact facing (+1, -1) of the
  // part's triangle i unless the answer is `all` for a part that is not eligible.
  ClosedPartKeep decide(uint32_t part, const glm::vec4& light, std::vector<int8_t>& facing) const;
};

}  // namespace sombra
