#include "sombra/octree/voxel_test.hpp"

#include <cmath>

namespace sombra {
namespace {

constexpr double kRelativeBound = 6.0 * 0x1p-24;
constexpr double kAbsoluteBound = 0x1p-120;

bool isZero(const glm::vec4& p) { return p.x == 0.0f && p.y == 0.0f && p.z == 0.0f && p.w == 0.0f; }

// B of voxel_test.hpp for the plane over a box whose coordinates are at most `extent` in magnitude.
double errorBound(const glm::dvec4& p, const glm::dvec3& extent) {
  return kRelativeBound * (std::abs(p.x) * extent.x + std::abs(p.y) * extent.y + std::abs(p.z) * extent.z +
                           std::abs(p.w)) +
         kAbsoluteBound;
}

int signBeyond(double value, double radius, double bound) {
  if (!(std::isfinite(value) && std::isfinite(radius) && std::isfinite(bound))) return kPotential;
  if (value - radius > bound) return 1;
  if (value + radius < -bound) return -1;
  return kPotential;
}

}  // namespace

int provenFacing(const glm::vec4& plane, const VoxelBox& box) {
  if (isZero(plane)) return 0;
  const glm::dvec4 p(plane);
  const double value = p.x * box.center.x + p.y * box.center.y + p.z * box.center.z + p.w;
  const double radius = std::abs(p.x) * box.half.x + std::abs(p.y) * box.half.y + std::abs(p.z) * box.half.z;
  return signBeyond(value, radius, errorBound(p, glm::abs(box.center) + box.half));
}

int8_t classifyInstance(const InstancePlanes& planes, uint32_t instance, const VoxelBox& box) {
  return classifyInstance(planes.slots(instance), planes.slotCount(), box);
}

int8_t classifyInstance(const glm::vec4* slots, uint32_t slotCount, const VoxelBox& box) {
  int m = 0;
  for (uint32_t s = 0; s < slotCount; ++s) {
    const int f = provenFacing(slots[s], box);
    if (f == kPotential) return kPotential;
    m += f;
  }
  return static_cast<int8_t>(m);
}

std::array<int8_t, 8> classifyChildren(const glm::vec4* slots, uint32_t slotCount, const VoxelBox& parent,
                                       double margin) {
  std::array<int8_t, 8> result{};
  uint32_t potential = 0;  // bit k: child k is PE
  const glm::dvec3 extent = glm::abs(parent.center) + parent.half + margin;
  const glm::dvec3 childHalf = 0.5 * parent.half + margin;
  for (uint32_t s = 0; s < slotCount; ++s) {
    if (isZero(slots[s])) continue;
    const glm::dvec4 p(slots[s]);
    const double bound = errorBound(p, extent);
    // A finite bound makes every term below finite, so the comparisons need no further checks.
    if (!std::isfinite(bound)) {
      potential = 0xFF;
      break;
    }
    const double centre = p.x * parent.center.x + p.y * parent.center.y + p.z * parent.center.z + p.w;
    const glm::dvec3 step = 0.5 * glm::dvec3(p) * parent.half;
    const double radius = std::abs(p.x) * childHalf.x + std::abs(p.y) * childHalf.y + std::abs(p.z) * childHalf.z;
    const double above = bound + radius;
    uint32_t front = 0, back = 0;
    // The children's values lie within |step| of the centre: a slot far from the whole parent
    // faces the same way in all of them.
    if (std::abs(centre) - (std::abs(step.x) + std::abs(step.y) + std::abs(step.z)) > above) {
      (centre > 0.0 ? front : back) = 0xFF;
    } else {
      const double x[2] = {centre - step.x, centre + step.x};
      for (uint32_t k = 0; k < 8; ++k) {
        const double value = x[k & 1] + ((k & 2) ? step.y : -step.y) + ((k & 4) ? step.z : -step.z);
        front |= static_cast<uint32_t>(value > above) << k;
        back |= static_cast<uint32_t>(value < -above) << k;
      }
    }
    potential |= ~(front | back) & 0xFFu;
    if (potential == 0xFF) break;
    for (uint32_t k = 0; k < 8; ++k)
      result[k] = static_cast<int8_t>(result[k] + static_cast<int>((front >> k) & 1) - static_cast<int>((back >> k) & 1));
  }
  for (uint32_t k = 0; k < 8; ++k)
    if (potential & (1u << k)) result[k] = kPotential;
  return result;
}

}  // namespace sombra
