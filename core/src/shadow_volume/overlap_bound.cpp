#include "sombra/shadow_volume/overlap_bound.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "sombra/util/check.hpp"

namespace sombra {
namespace {

// Cube faces are widened by this share of their half-width so that a direction on the border of
// two faces is in both: rounding in the clipping never loses a triangle from the face where a
// sample's direction lands.
constexpr double kFaceWidening = 1e-3;
// A clipped triangle this close to the light (relative to its extent) reaches it.
constexpr double kReachesLight = 1e-9;
// Projected bounding boxes are widened by this much of [-1, 1]: far more than the rounding of the
// projection (double, from float corners), far less than a cell, so a small triangle marks one
// cell, or the few whose border it straddles.
constexpr double kBoxWidening = 1e-7;

// Counts per cell of one square grid, added as rectangles through a difference array.
class CellGrid {
 public:
  explicit CellGrid(uint32_t cells) : n_(cells), differences_(size_t(cells + 1) * (cells + 1), 0) {}

  void addGrid(const CellGrid& other) {
    for (size_t i = 0; i < differences_.size(); ++i) differences_[i] += other.differences_[i];
  }

  uint32_t cells() const { return n_; }

  // Adds one to the cells [i0, i1] x [j0, j1] (inclusive, within the grid).
  void add(uint32_t i0, uint32_t i1, uint32_t j0, uint32_t j1) {
    differences_[at(i0, j0)] += 1;
    differences_[at(i1 + 1, j0)] -= 1;
    differences_[at(i0, j1 + 1)] -= 1;
    differences_[at(i1 + 1, j1 + 1)] += 1;
  }
  void addAll() { add(0, n_ - 1, 0, n_ - 1); }

  // The cell range a coordinate interval [lo, hi] of [-1, 1] meets, widened by kBoxWidening.
  std::array<uint32_t, 2> range(double lo, double hi) const {
    const auto cell = [&](double t) {
      const double c = std::floor((t + 1.0) * 0.5 * n_);
      return uint32_t(c < 0.0 ? 0.0 : (c > n_ - 1.0 ? n_ - 1.0 : c));
    };
    return {cell(lo - kBoxWidening), cell(hi + kBoxWidening)};
  }

  // The largest count of a cell; turns the differences into the counts.
  uint64_t fullest() {
    int64_t best = 0;
    for (uint32_t j = 0; j < n_; ++j)
      for (uint32_t i = 0; i < n_; ++i) {
        int64_t& s = differences_[at(i, j)];
        s += (i > 0 ? differences_[at(i - 1, j)] : 0) + (j > 0 ? differences_[at(i, j - 1)] : 0) -
             (i > 0 && j > 0 ? differences_[at(i - 1, j - 1)] : 0);
        best = std::max(best, s);
      }
    return uint64_t(best);
  }

 private:
  size_t at(uint32_t i, uint32_t j) const { return size_t(j) * (n_ + 1) + i; }

  uint32_t n_;
  std::vector<int64_t> differences_;
};

// A point in the coordinates of one cube face: x and y across it, z along its axis.
using FacePoint = glm::dvec3;
// A triangle clipped by four planes has at most 7 corners.
struct Polygon {
  std::array<FacePoint, 8> corners;
  uint32_t size = 0;
  void push(const FacePoint& p) { corners[size++] = p; }
};

// Keeps the part of `polygon` where distance(p) >= 0 (Sutherland-Hodgman).
template <typename Distance>
Polygon clip(const Polygon& polygon, Distance distance) {
  Polygon out;
  for (uint32_t i = 0; i < polygon.size; ++i) {
    const FacePoint& a = polygon.corners[i];
    const FacePoint& b = polygon.corners[(i + 1) % polygon.size];
    const double da = distance(a), db = distance(b);
    if (da >= 0.0) out.push(a);
    if ((da >= 0.0) != (db >= 0.0)) out.push(a + (b - a) * (da / (da - db)));
  }
  return out;
}

// Marks on `grid` the cells of face `face` (axis face / 2, negative for odd faces) that triangle
// `q` (corners relative to the light) is seen through.
void markFace(CellGrid& grid, uint32_t face, const std::array<glm::dvec3, 3>& q) {
  const int k = int(face / 2);
  const double sign = face % 2 == 0 ? 1.0 : -1.0;
  Polygon polygon;
  for (const glm::dvec3& p : q) polygon.push(FacePoint(p[(k + 1) % 3], p[(k + 2) % 3], sign * p[k]));
  // The four sides of the widened face pyramid, each keeping the points p with distance(p) >= 0.
  const std::array<std::array<double, 2>, 4> planes = {{{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}}};
  const auto distance = [](const std::array<double, 2>& plane) {
    return [&plane](const FacePoint& p) { return (1.0 + kFaceWidening) * p.z - plane[0] * p.x - plane[1] * p.y; };
  };
  bool inside = true;
  for (const auto& plane : planes) {
    const auto& c = polygon.corners;
    const double d0 = distance(plane)(c[0]), d1 = distance(plane)(c[1]), d2 = distance(plane)(c[2]);
    if (d0 < 0.0 && d1 < 0.0 && d2 < 0.0) return;
    inside = inside && d0 >= 0.0 && d1 >= 0.0 && d2 >= 0.0;
  }
  // Most triangles lie within one face's pyramid and need no clipping.
  for (size_t p = 0; p < planes.size() && !inside; ++p) {
    polygon = clip(polygon, distance(planes[p]));
    if (polygon.size == 0) return;
  }
  double zMin = polygon.corners[0].z, zMax = zMin;
  for (uint32_t c = 0; c < polygon.size; ++c) {
    const FacePoint& p = polygon.corners[c];
    zMin = std::min(zMin, p.z);
    zMax = std::max(zMax, p.z);
  }
  if (!(zMin > kReachesLight * zMax)) {
    grid.addAll();
    return;
  }
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (uint32_t c = 0; c < polygon.size; ++c) {
    const FacePoint& p = polygon.corners[c];
    u0 = std::min(u0, p.x / p.z);
    u1 = std::max(u1, p.x / p.z);
    v0 = std::min(v0, p.y / p.z);
    v1 = std::max(v1, p.y / p.z);
  }
  const auto i = grid.range(u0, u1), j = grid.range(v0, v1);
  grid.add(i[0], i[1], j[0], j[1]);
}

uint64_t pointLightBound(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                         const glm::dvec3& light, uint32_t cells) {
  // Six grids per thread, made in place (a grid is half a megabyte at 256 cells); chunks large
  // enough that a small scene uses one thread's grids only.
  tbb::enumerable_thread_specific<std::vector<CellGrid>> perThread([&] {
    std::vector<CellGrid> faces;
    faces.reserve(6);
    for (uint32_t face = 0; face < 6; ++face) faces.emplace_back(cells);
    return faces;
  });
  tbb::parallel_for(tbb::blocked_range<size_t>(0, triangles.size(), 1 << 16), [&](const tbb::blocked_range<size_t>& range) {
    std::vector<CellGrid>& faces = perThread.local();
    for (size_t i = range.begin(); i != range.end(); ++i) {
      const glm::uvec3& t = triangles[i];
      const std::array<glm::dvec3, 3> q = {glm::dvec3(positions[t.x]) - light, glm::dvec3(positions[t.y]) - light,
                                           glm::dvec3(positions[t.z]) - light};
      for (uint32_t face = 0; face < 6; ++face) markFace(faces[face], face, q);
    }
  });
  auto local = perThread.begin();
  std::vector<CellGrid>& faces = *local;
  for (++local; local != perThread.end(); ++local)
    for (uint32_t face = 0; face < 6; ++face) faces[face].addGrid((*local)[face]);
  uint64_t best = 0;
  for (CellGrid& face : faces) best = std::max(best, face.fullest());
  return best;
}

uint64_t directionalLightBound(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                               const glm::dvec3& towardsLight, uint32_t cells) {
  const glm::dvec3 d = glm::normalize(towardsLight);
  const glm::dvec3 helper = std::abs(d.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 a = glm::normalize(glm::cross(d, helper)), b = glm::cross(d, a);
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (const glm::vec3& p : positions) {
    u0 = std::min(u0, glm::dot(glm::dvec3(p), a));
    u1 = std::max(u1, glm::dot(glm::dvec3(p), a));
    v0 = std::min(v0, glm::dot(glm::dvec3(p), b));
    v1 = std::max(v1, glm::dot(glm::dvec3(p), b));
  }
  // Coordinates mapped to [-1, 1] across the scene's extent.
  const double su = u1 > u0 ? 2.0 / (u1 - u0) : 1.0, sv = v1 > v0 ? 2.0 / (v1 - v0) : 1.0;
  CellGrid grid(cells);
  for (const glm::uvec3& t : triangles) {
    double tu0 = 1e300, tu1 = -1e300, tv0 = 1e300, tv1 = -1e300;
    for (const uint32_t v : {t.x, t.y, t.z}) {
      const double u = (glm::dot(glm::dvec3(positions[v]), a) - u0) * su - 1.0;
      const double w = (glm::dot(glm::dvec3(positions[v]), b) - v0) * sv - 1.0;
      tu0 = std::min(tu0, u);
      tu1 = std::max(tu1, u);
      tv0 = std::min(tv0, w);
      tv1 = std::max(tv1, w);
    }
    const auto i = grid.range(tu0, tu1), j = grid.range(tv0, tv1);
    grid.add(i[0], i[1], j[0], j[1]);
  }
  return grid.fullest();
}

}  // namespace

uint32_t volumeOverlapBound(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                            const glm::vec4& light, uint32_t cells) {
  SOMBRA_CHECK_GT(cells, 0u);
  if (triangles.empty()) return 0;
  const uint64_t bound = light.w != 0.0f
                             ? pointLightBound(positions, triangles, glm::dvec3(light) / double(light.w), cells)
                             : directionalLightBound(positions, triangles, glm::dvec3(light), cells);
  return uint32_t(std::min<uint64_t>(bound, triangles.size()));
}

}  // namespace sombra
