#include "sombra/octree/outside_cell_test.hpp"

#include <cmath>

namespace sombra {
namespace {

constexpr double kRelativeBound = 6.0 * 0x1p-24;
constexpr double kPointBound = 0x1p-120;
constexpr double kDirectionBound = kPointBound / kOutsideMinDirection;
constexpr double kMaxCoefficient = 0x1p60;

}  // namespace

int provenFacing(const glm::vec4& plane, const OutsideGeometry& geometry, const OutsideRegion& region) {
  if (plane.x == 0.0f && plane.y == 0.0f && plane.z == 0.0f && plane.w == 0.0f) return 0;
  const glm::dvec4 p(plane);
  for (int i = 0; i < 4; ++i)
    if (!(std::abs(p[i]) < kMaxCoefficient)) return kPotential;
  const glm::dvec3& c = geometry.center();
  const glm::dvec3& h = geometry.half();
  const glm::dvec3 a = glm::dvec3(p) * h;                 // F's q coefficients
  const double d = p.x * c.x + p.y * c.y + p.z * c.z + p.w;  // F's w coefficient
  const glm::dvec3 pa = glm::abs(a);
  const double pd = std::abs(p.x * c.x) + std::abs(p.y * c.y) + std::abs(p.z * c.z) + std::abs(p.w);
  int sign = 0;
  for (uint32_t k = 0; k < 8; ++k) {
    const glm::dvec4& q = region.corners[k];
    const double value = a.x * q.x + a.y * q.y + a.z * q.z + d * q.w;
    const double penalty =
        kRelativeBound * (pa.x * std::abs(q.x) + pa.y * std::abs(q.y) + pa.z * std::abs(q.z) + pd * std::abs(q.w)) +
        (q.w == 0.0 ? kDirectionBound : kPointBound);
    if (!(std::isfinite(value) && std::isfinite(penalty))) return kPotential;
    const int here = value > penalty ? 1 : value < -penalty ? -1 : 0;
    if (here == 0 || (sign != 0 && here != sign)) return kPotential;
    sign = here;
  }
  return sign;
}

int8_t classifyInstance(const glm::vec4* slots, uint32_t slotCount, const OutsideGeometry& geometry,
                        const OutsideRegion& region) {
  int m = 0;
  for (uint32_t s = 0; s < slotCount; ++s) {
    const int f = provenFacing(slots[s], geometry, region);
    if (f == kPotential) return kPotential;
    m += f;
  }
  return static_cast<int8_t>(m);
}

}  // namespace sombra
