#include "sombra/scene/triangle_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sombra {
namespace {

constexpr uint32_t kLeafTriangles = 4;
// Allowances for the rounding of the double arithmetic below: relative to the result, and
// relative to the magnitude of the coordinates it was computed from (differences of doubles
// converted from floats are exact; the few products and sums after them lose a few 2^-53).
constexpr double kRelative = 1e-9;
constexpr double kOfCoordinates = 1e-12;

double magnitude(const glm::dvec3& p) { return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}); }

double pointSegmentDistanceSquared(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  double t = length2 > 0.0 ? glm::dot(p - a, ab) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const glm::dvec3 d = p - (a + t * ab);
  return glm::dot(d, d);
}

double pointTriangleDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double n2 = glm::dot(n, n);
  if (n2 > 0.0) {
    // Inside the prism over the triangle: the distance to its plane.
    const bool inside = glm::dot(glm::cross(b - a, p - a), n) >= 0.0 && glm::dot(glm::cross(c - b, p - b), n) >= 0.0 &&
                        glm::dot(glm::cross(a - c, p - c), n) >= 0.0;
    if (inside) return std::abs(glm::dot(p - a, n)) / std::sqrt(n2);
  }
  return std::sqrt(std::min({pointSegmentDistanceSquared(p, a, b), pointSegmentDistanceSquared(p, b, c),
                             pointSegmentDistanceSquared(p, c, a)}));
}

// Squared distance between the segments p0 p1 and q0 q1 (either may be a point): the closest
// points' parameters minimised in turn over [0, 1] (Ericson, Real-Time Collision Detection 5.1.9).
double segmentSegmentDistanceSquared(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0,
                                     const glm::dvec3& q1) {
  const glm::dvec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
  double s = 0.0, t = 0.0;
  if (a <= 0.0 && e <= 0.0) {
    // Two points.
  } else if (a <= 0.0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = glm::dot(d1, r);
    if (e <= 0.0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = glm::dot(d1, d2);
      const double denominator = a * e - b * b;
      s = denominator > 0.0 ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  const glm::dvec3 d = (p0 + s * d1) - (q0 + t * d2);
  return glm::dot(d, d);
}

double boxDistanceSquared(const glm::dvec3& p, const glm::dvec3& low, const glm::dvec3& high) {
  const glm::dvec3 d = glm::max(glm::max(low - p, p - high), glm::dvec3(0.0));
  return glm::dot(d, d);
}

// Whether the segment from p to p + d meets the box [low - g, high + g].
bool segmentMeetsBox(const glm::dvec3& p, const glm::dvec3& d, glm::dvec3 low, glm::dvec3 high, double g) {
  low -= g;
  high += g;
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (p[i] < low[i] || p[i] > high[i]) return false;
      continue;
    }
    double a = (low[i] - p[i]) / d[i], b = (high[i] - p[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

TriangleTree::TriangleTree(const Scene& scene) {
  corners_.reserve(3 * scene.triangles.size());
  std::vector<glm::dvec3> centroids;
  centroids.reserve(scene.triangles.size());
  for (const glm::uvec3& t : scene.triangles) {
    for (int k = 0; k < 3; ++k) corners_.push_back(glm::dvec3(scene.positions[t[k]]));
    const size_t first = corners_.size() - 3;
    centroids.push_back((corners_[first] + corners_[first + 1] + corners_[first + 2]) / 3.0);
  }
  order_.resize(scene.triangles.size());
  std::iota(order_.begin(), order_.end(), 0u);
  if (!order_.empty()) build(0, uint32_t(order_.size()), centroids);
}

uint32_t TriangleTree::build(uint32_t begin, uint32_t end, std::vector<glm::dvec3>& centroids) {
  const auto index = uint32_t(nodes_.size());
  nodes_.emplace_back();
  glm::dvec3 low(std::numeric_limits<double>::infinity()), high(-std::numeric_limits<double>::infinity());
  glm::dvec3 centroidLow = low, centroidHigh = high;
  for (uint32_t i = begin; i < end; ++i) {
    for (int k = 0; k < 3; ++k) {
      low = glm::min(low, corners_[3 * order_[i] + k]);
      high = glm::max(high, corners_[3 * order_[i] + k]);
    }
    centroidLow = glm::min(centroidLow, centroids[order_[i]]);
    centroidHigh = glm::max(centroidHigh, centroids[order_[i]]);
  }
  nodes_[index].low = low;
  nodes_[index].high = high;
  if (end - begin <= kLeafTriangles) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  const glm::dvec3 extent = centroidHigh - centroidLow;
  const int axis = extent.x >= extent.y ? (extent.x >= extent.z ? 0 : 2) : (extent.y >= extent.z ? 1 : 2);
  const uint32_t middle = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                   [&](uint32_t a, uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
  build(begin, middle, centroids);
  const uint32_t second = build(middle, end, centroids);
  nodes_[index].first = second;
  return index;
}

double TriangleTree::nearestDistance(const glm::dvec3& point) const {
  double best = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return best;
  std::vector<uint32_t> stack = {0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    const uint32_t index = stack.back();
    stack.pop_back();
    if (std::sqrt(boxDistanceSquared(point, node.low, node.high)) * (1.0 - kRelative) > best) continue;
    if (node.count == 0) {
      // Nearer child last, so that it is searched first.
      const uint32_t a = index + 1, b = node.first;
      const bool aNearer = boxDistanceSquared(point, nodes_[a].low, nodes_[a].high) <=
                           boxDistanceSquared(point, nodes_[b].low, nodes_[b].high);
      stack.push_back(aNearer ? b : a);
      stack.push_back(aNearer ? a : b);
      continue;
    }
    for (uint32_t i = node.first; i < node.first + node.count; ++i) {
      const glm::dvec3* c = &corners_[3 * order_[i]];
      const double scale = std::max({magnitude(point), magnitude(c[0]), magnitude(c[1]), magnitude(c[2])});
      const double d = pointTriangleDistance(point, c[0], c[1], c[2]);
      best = std::min(best, std::max(0.0, d * (1.0 - kRelative) - kOfCoordinates * scale));
    }
  }
  return best;
}

bool TriangleTree::edgeNear(const glm::dvec3& from, const glm::dvec4& to, double radius,
                            const std::function<bool(uint32_t, uint32_t)>& counts) const {
  if (nodes_.empty()) return false;
  const Node& root = nodes_[0];
  const double scale = std::max({magnitude(from), magnitude(root.low), magnitude(root.high)});
  // A ray is cut where it is farther from every corner of the scene than the radius.
  glm::dvec3 end;
  if (to.w != 0.0) {
    end = glm::dvec3(to) / to.w;
  } else {
    const double reach = glm::length(from - 0.5 * (root.low + root.high)) + glm::length(root.high - root.low);
    end = from + (reach + 2.0 * radius) * glm::normalize(glm::dvec3(to));
  }
  const double grown = radius * (1.0 + kRelative) + kOfCoordinates * std::max(scale, magnitude(end));
  const glm::dvec3 along = end - from;
  std::vector<uint32_t> stack = {0};
  while (!stack.empty()) {
    const uint32_t index = stack.back();
    const Node& node = nodes_[index];
    stack.pop_back();
    if (!segmentMeetsBox(from, along, node.low, node.high, grown)) continue;
    if (node.count == 0) {
      stack.push_back(index + 1);
      stack.push_back(node.first);
      continue;
    }
    for (uint32_t i = node.first; i < node.first + node.count; ++i) {
      const glm::dvec3* c = &corners_[3 * order_[i]];
      for (uint32_t k = 0; k < 3; ++k)
        if (segmentSegmentDistanceSquared(from, end, c[k], c[(k + 1) % 3]) <= grown * grown &&
            (!counts || counts(order_[i], k)))
          return true;
    }
  }
  return false;
}

}  // namespace sombra
