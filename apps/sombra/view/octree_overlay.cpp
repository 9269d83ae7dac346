#include "octree_overlay.hpp"

#include <array>

#include "sombra/octree/parameters.hpp"

namespace sombra::cli::view {
namespace {

// The light's voxel white, its ancestors fading to dark green towards the root.
Rgb levelColour(uint32_t level, uint32_t depth) {
  if (level == depth) return {255, 255, 255};
  const float t = depth == 0 ? 0.0f : float(level) / float(depth);
  return {uint8_t(40 * t), uint8_t(90 + 140 * t), uint8_t(60 * t)};
}

void drawBox(Image& image, const ViewProjection& projection, const VoxelBox& box, const Rgb& colour) {
  std::array<glm::vec3, 8> corners;
  for (uint32_t c = 0; c < 8; ++c)
    corners[c] = glm::vec3(box.center + box.half * glm::dvec3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1));
  for (uint32_t c = 0; c < 8; ++c)
    for (uint32_t axis = 1; axis < 8; axis <<= 1) {
      if (c & axis) continue;
      const auto segment = projection.projectSegment(corners[c], corners[c | axis]);
      if (segment) drawLine(image, (*segment)[0], (*segment)[1], colour);
    }
}

}  // namespace

OctreeOverlay::OctreeOverlay(const Scene& scene)
    : geometry_(scene.bounds(), OctreeParameters{}.depth, OctreeParameters{}.scale) {}

std::optional<uint64_t> OctreeOverlay::draw(Image& image, const ViewProjection& projection, const glm::vec4& light) const {
  if (light.w == 0.0f) return std::nullopt;
  const std::optional<uint64_t> voxel = geometry_.lowestVoxel(glm::vec3(light) / light.w);
  if (!voxel) return std::nullopt;
  // Root first, so that the deeper (smaller) boxes are drawn over the larger ones.
  std::array<uint64_t, kMaxOctreeDepth + 1> path{};
  uint32_t levels = 0;
  for (uint64_t node = *voxel;; node = OctreeGeometry::parent(node)) {
    path[levels++] = node;
    if (node == 0) break;
  }
  for (uint32_t i = levels; i-- > 0;) {
    const uint64_t node = path[i];
    drawBox(image, projection, geometry_.box(node), levelColour(OctreeGeometry::levelOf(node), geometry_.depth()));
  }
  return voxel;
}

}  // namespace sombra::cli::view
