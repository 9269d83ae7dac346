#pragma once
// For hssv: the octree voxel holding the light and the cells on its path up to the root (the
// nodes whose edge groups the traversal reads, Ch. 7.4), as box wireframes over the view.
#include <cstdint>
#include <optional>

#include "projection.hpp"
#include "sombra/octree/geometry.hpp"
#include "sombra/scene/scene.hpp"

namespace sombra::cli::view {

class OctreeOverlay {
 public:
  // The octree geometry hssv builds: the default OctreeParameters over the scene's bounds.
  explicit OctreeOverlay(const Scene& scene);

  // Draws the path's boxes, the light's voxel brightest; returns the voxel, or nothing when the
  // light is outside the root box (or directional) and hssv takes the brute-force path.
  std::optional<uint64_t> draw(Image& image, const ViewProjection& projection, const glm::vec4& light) const;

 private:
  OctreeGeometry geometry_;
};

}  // namespace sombra::cli::view
