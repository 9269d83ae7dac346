// Per light: the exact facing of a part's triangles, and the side of the light (closed_parts.hpp).
#include <algorithm>
#include <stdexcept>

#include "sombra/topology/closed_parts.hpp"
#include "topology/closed_parts_impl.hpp"

namespace sombra {

ClosedPartKeep ClosedParts::Impl::decide(uint32_t partIndex, const glm::vec4& light, std::vector<int8_t>& facing) const {
  const ClosedPart& part = parts[partIndex];
  if (part.status != ClosedPartStatus::eligible) return ClosedPartKeep::all;
  using FT = ExactKernel::FT;
  using Point = ExactKernel::Point_3;
  const bool directional = light.w == 0.0f;
  const Point lightPoint = directional ? Point(0, 0, 0)
                                       : Point(FT(double(light.x)) / FT(double(light.w)),
                                               FT(double(light.y)) / FT(double(light.w)),
                                               FT(double(light.z)) / FT(double(light.w)));
  const ExactKernel::Vector_3 direction(light.x, light.y, light.z);
  facing.resize(part.triangles.size());
  for (size_t i = 0; i < part.triangles.size(); ++i) {
    const glm::uvec3& t = triangles[part.triangles[i]];
    const glm::vec3 &a = positions[t[0]], &b = positions[t[1]], &c = positions[t[2]];
    const Point pa(a.x, a.y, a.z), pb(b.x, b.y, b.z), pc(c.x, c.y, c.z);
    const CGAL::Orientation o =
        directional ? CGAL::orientation(pb - pa, pc - pa, direction) : CGAL::orientation(pa, pb, pc, lightPoint);
    if (o == CGAL::COPLANAR) return ClosedPartKeep::all;
    facing[i] = o == CGAL::POSITIVE ? 1 : -1;
  }
  int windingAtLight = 0;
  if (!directional) {
    const CGAL::Bounded_side side = (*surfaces[partIndex]->side)(lightPoint);
    if (side == CGAL::ON_BOUNDARY) return ClosedPartKeep::all;
    if (side == CGAL::ON_BOUNDED_SIDE) windingAtLight = part.orientation;
  }
  return windingAtLight == std::min(0, int(part.orientation)) ? ClosedPartKeep::lightFacing
                                                                : ClosedPartKeep::facingAway;
}

namespace {

void checkLight(const glm::vec4& light) {
  if (light.w < 0.0f || (light.w == 0.0f && light.x == 0.0f && light.y == 0.0f && light.z == 0.0f))
    throw std::invalid_argument("ClosedParts: the light must have w >= 0 and not be the zero direction");
}

}  // namespace

std::vector<ClosedPartKeep> ClosedParts::keep(const glm::vec4& light) const {
  checkLight(light);
  std::vector<ClosedPartKeep> keep(impl_->parts.size());
  std::vector<int8_t> facing;
  for (uint32_t p = 0; p < keep.size(); ++p) keep[p] = impl_->decide(p, light, facing);
  return keep;
}

std::vector<uint8_t> ClosedParts::dropped(const glm::vec4& light) const {
  checkLight(light);
  std::vector<uint8_t> dropped(impl_->triangles.size(), 0);
  std::vector<int8_t> facing;
  for (uint32_t p = 0; p < impl_->parts.size(); ++p) {
    const ClosedPartKeep rule = impl_->decide(p, light, facing);
    if (rule == ClosedPartKeep::all) continue;
    const int8_t drop = rule == ClosedPartKeep::lightFacing ? -1 : 1;
    const ClosedPart& part = impl_->parts[p];
    for (size_t i = 0; i < part.triangles.size(); ++i)
      if (facing[i] == drop) dropped[part.triangles[i]] = 1;
  }
  return dropped;
}

}  // namespace sombra
