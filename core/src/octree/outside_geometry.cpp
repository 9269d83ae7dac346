#include "sombra/octree/outside_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "sombra/octree/geometry.hpp"

namespace sombra {
namespace {

constexpr double kGrowth = 0x1p-20;

}  // namespace

OutsideGeometry::OutsideGeometry(const glm::dvec3& rootMin, const glm::dvec3& rootMax, uint32_t depth, double far)
    : depth_(depth),
      far_(far),
      rootMin_(rootMin),
      rootMax_(rootMax),
      center_(0.5 * (rootMin + rootMax)),
      half_(0.5 * (rootMax - rootMin)) {
  const uint32_t bands = 1u << depth_;
  // A point outside the closed box has some |q_a| >= 1 - 2^-52 * M / H_a (the rounding of C and H):
  // band 0 reaches down to below that.
  const double largest = std::max({std::abs(rootMin.x), std::abs(rootMin.y), std::abs(rootMin.z), std::abs(rootMax.x),
                                   std::abs(rootMax.y), std::abs(rootMax.z)});
  const double thinnest = std::min({half_.x, half_.y, half_.z});
  radii_[0] = std::max(0.0, 1.0 - kGrowth - 0x1p-50 * largest / thinnest);
  for (uint32_t k = 1; k < bands; ++k)
    radii_[k] = std::pow(far_, static_cast<double>(k) / static_cast<double>(bands - 1));
  radii_[bands] = INFINITY;
}

uint64_t OutsideGeometry::nodeCount() const { return depth_ ? OctreeGeometry::levelOffset(depth_ + 1) : 0; }

std::optional<OutsideCell> OutsideGeometry::cell(const glm::vec4& light) const {
  if (depth_ == 0 || (light.w != 0.0f && light.w != 1.0f)) return std::nullopt;
  const glm::dvec3 p(light);
  bool outside = false;  // exactly as OctreeGeometry::lowestVoxel() decides
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(p[a]) || std::abs(p[a]) > kOutsideMaxCoordinate) return std::nullopt;
    outside = outside || p[a] < rootMin_[a] || p[a] > rootMax_[a];
  }
  if (light.w == 1.0f && !outside) return std::nullopt;
  const glm::dvec3 q = light.w == 1.0f ? (p - center_) / half_ : p / half_;
  uint32_t axis = 0;
  for (uint32_t a = 1; a < 3; ++a)
    if (std::abs(q[a]) > std::abs(q[axis])) axis = a;
  const double r = std::abs(q[axis]);
  if (light.w == 0.0f && r < kOutsideMinDirection) return std::nullopt;
  const uint32_t cells = 1u << depth_;
  const auto index = [&](double t) {
    return static_cast<uint32_t>(std::clamp(std::floor((t / r + 1.0) * 0.5 * cells), 0.0, cells - 1.0));
  };
  const uint32_t u = index(q[(axis + 1) % 3]), v = index(q[(axis + 2) % 3]);
  const uint32_t band =
      light.w == 0.0f ? cells - 1
                      : static_cast<uint32_t>(std::upper_bound(radii_.begin() + 1, radii_.begin() + cells, r) -
                                              (radii_.begin() + 1));
  uint64_t morton = 0;
  for (uint32_t i = 0; i < depth_; ++i)
    morton |= uint64_t{(u >> i) & 1u} << (3 * i) | uint64_t{(v >> i) & 1u} << (3 * i + 1) |
              uint64_t{(band >> i) & 1u} << (3 * i + 2);
  return OutsideCell{2 * axis + (q[axis] > 0.0 ? 1u : 0u), OctreeGeometry::levelOffset(depth_) + morton};
}

OutsideRegion OutsideGeometry::region(uint32_t face, uint64_t node) const {
  const uint32_t level = OctreeGeometry::levelOf(node);
  const glm::uvec3 c = OctreeGeometry::coordinates(node);
  const double size = 2.0 / static_cast<double>(1u << level);
  const double u0 = -1.0 + c.x * size - kGrowth, u1 = -1.0 + (c.x + 1) * size + kGrowth;
  const double v0 = -1.0 + c.y * size - kGrowth, v1 = -1.0 + (c.y + 1) * size + kGrowth;
  const uint32_t span = 1u << (depth_ - level);
  const uint32_t k0 = c.z * span, k1 = (c.z + 1) * span;
  const double inner = k0 == 0 ? radii_[0] : radii_[k0] * (1.0 - kGrowth);
  OutsideRegion region;
  region.unbounded = k1 == (1u << depth_);
  const double outer = region.unbounded ? 1.0 : radii_[k1] * (1.0 + kGrowth);
  const uint32_t axis = face / 2;
  const double sign = face % 2 ? 1.0 : -1.0;
  for (uint32_t k = 0; k < 8; ++k) {
    const bool far = k >= 4;
    const double r = far ? outer : inner;
    glm::dvec4 corner(0.0, 0.0, 0.0, far && region.unbounded ? 0.0 : 1.0);
    corner[axis] = sign * r;
    corner[(axis + 1) % 3] = ((k & 1) ? u1 : u0) * r;
    corner[(axis + 2) % 3] = ((k & 2) ? v1 : v0) * r;
    region.corners[k] = corner;
  }
  return region;
}

}  // namespace sombra
