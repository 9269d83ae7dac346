#include "sombra/octree/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace sombra {

OctreeGeometry::OctreeGeometry(const Bounds& bounds, uint32_t depth, float scale) : depth_(depth) {
  const glm::dvec3 center = 0.5 * (glm::dvec3(bounds.min) + glm::dvec3(bounds.max));
  glm::dvec3 half = 0.5 * double{scale} * (glm::dvec3(bounds.max) - glm::dvec3(bounds.min));
  double widest = std::max({half.x, half.y, half.z});
  if (widest <= 0.0) widest = 1.0;
  half = glm::max(half, glm::dvec3(widest / 8.0));
  rootMin_ = center - half;
  rootMax_ = center + half;
  margin_ = std::ldexp(2.0 * widest, -20);
}

OctreeGeometry::OctreeGeometry(const glm::dvec3& rootMin, const glm::dvec3& rootMax, uint32_t depth)
    : depth_(depth), rootMin_(rootMin), rootMax_(rootMax) {
  const glm::dvec3 extent = rootMax - rootMin;
  margin_ = std::ldexp(std::max({extent.x, extent.y, extent.z}), -20);
}

uint32_t OctreeGeometry::levelOf(uint64_t node) {
  uint32_t level = 0;
  while (node >= levelOffset(level + 1)) ++level;
  return level;
}

glm::uvec3 OctreeGeometry::coordinates(uint64_t node) {
  const uint32_t level = levelOf(node);
  const uint64_t morton = node - levelOffset(level);
  glm::uvec3 c(0);
  for (uint32_t i = 0; i < level; ++i) {
    c.x |= static_cast<uint32_t>((morton >> (3 * i)) & 1) << i;
    c.y |= static_cast<uint32_t>((morton >> (3 * i + 1)) & 1) << i;
    c.z |= static_cast<uint32_t>((morton >> (3 * i + 2)) & 1) << i;
  }
  return c;
}

VoxelBox OctreeGeometry::box(uint64_t node) const {
  const uint32_t level = levelOf(node);
  const glm::dvec3 size = (rootMax_ - rootMin_) / static_cast<double>(uint64_t{1} << level);
  return {rootMin_ + (glm::dvec3(coordinates(node)) + 0.5) * size, 0.5 * size};
}

std::optional<uint64_t> OctreeGeometry::lowestVoxel(const glm::vec3& position) const {
  const glm::dvec3 p(position);
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(p[a]) || p[a] < rootMin_[a] || p[a] > rootMax_[a]) return std::nullopt;
  const double cells = static_cast<double>(uint64_t{1} << depth_);
  uint64_t morton = 0;
  glm::uvec3 cell;
  for (int a = 0; a < 3; ++a) {
    const double t = std::floor((p[a] - rootMin_[a]) / (rootMax_[a] - rootMin_[a]) * cells);
    cell[a] = static_cast<uint32_t>(std::clamp(t, 0.0, cells - 1.0));
  }
  for (uint32_t i = 0; i < depth_; ++i)
    for (int a = 0; a < 3; ++a) morton |= uint64_t{(cell[a] >> i) & 1u} << (3 * i + a);
  return levelOffset(depth_) + morton;
}

}  // namespace sombra
