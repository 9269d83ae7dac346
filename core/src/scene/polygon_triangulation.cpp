#include "polygon_triangulation.hpp"

#include <cmath>

namespace sombra {
namespace {

double cross2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Projects onto the coordinate plane most aligned with the polygon, oriented so that the polygon
// runs counter-clockwise there.
std::vector<glm::dvec2> projectCounterClockwise(const std::vector<glm::dvec3>& corners) {
  glm::dvec3 normal(0.0);
  for (size_t i = 0; i < corners.size(); ++i) normal += glm::cross(corners[i], corners[(i + 1) % corners.size()]);
  const glm::dvec3 a = glm::abs(normal);
  const int drop = a.x > a.y && a.x > a.z ? 0 : (a.y > a.z ? 1 : 2);
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  const bool flip = normal[drop] < 0.0;
  std::vector<glm::dvec2> projected;
  projected.reserve(corners.size());
  for (const auto& c : corners) projected.emplace_back(flip ? c[v] : c[u], flip ? c[u] : c[v]);
  return projected;
}

// Whether corner `ear` of `remaining` (with its neighbours) is a convex corner whose triangle
// holds no other remaining corner, on its border included.
bool isEar(const std::vector<glm::dvec2>& p, const std::vector<uint32_t>& remaining, size_t ear) {
  const size_t n = remaining.size();
  const uint32_t i0 = remaining[(ear + n - 1) % n], i1 = remaining[ear], i2 = remaining[(ear + 1) % n];
  const glm::dvec2 a = p[i0], b = p[i1], c = p[i2];
  if (cross2(a, b, c) <= 0.0) return false;
  for (uint32_t k : remaining) {
    const glm::dvec2 q = p[k];
    // Corners repeated at the ear's positions (polygons touching themselves) do not block it.
    if (q == a || q == b || q == c) continue;
    if (cross2(a, b, q) >= 0.0 && cross2(b, c, q) >= 0.0 && cross2(c, a, q) >= 0.0) return false;
  }
  return true;
}

}  // namespace

void triangulatePolygon(const std::vector<glm::dvec3>& corners, std::vector<glm::uvec3>& triangles) {
  const std::vector<glm::dvec2> p = projectCounterClockwise(corners);
  std::vector<uint32_t> remaining(corners.size());
  for (uint32_t i = 0; i < remaining.size(); ++i) remaining[i] = i;

  size_t start = 0;
  while (remaining.size() > 3) {
    const size_t n = remaining.size();
    size_t tried = 0;
    size_t ear = start % n;
    while (tried < n && !isEar(p, remaining, ear)) {
      ear = (ear + 1) % n;
      ++tried;
    }
    if (tried == n) break;
    triangles.emplace_back(remaining[(ear + n - 1) % n], remaining[ear], remaining[(ear + 1) % n]);
    remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(ear));
    start = ear;  // ears tend to follow each other; resuming here keeps convex polygons linear
  }
  for (size_t k = 1; k + 1 < remaining.size(); ++k)
    triangles.emplace_back(remaining[0], remaining[k], remaining[k + 1]);
}

}  // namespace sombra
