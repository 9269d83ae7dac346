#pragma once
// Cells of the hierarchy for lights outside the octree's root box and for directional lights
// (beyond the thesis, its Sec. 7.8 / Fig. 7.10 future work).
//
// Coordinates. With the root box's centre C and half extent H, a point x has box coordinates
// q = (x - C) / H (per axis), so the box is |q|_inf <= 1; a directional light (D, 0) has q = D / H.
// Face f (0..5) holds the q whose largest |q_a| is on axis a = f / 2 with sign s = f % 2 ? +1 : -1
// (ties go to the lower axis); on it, r = |q_a| is the distance and (u, v) = (q_{a+1}, q_{a+2}) / r,
// axes mod 3, the direction, both in [-1, 1].
//
// Trees. Each face is a complete tree of depth d numbered like the octree (geometry.hpp) over the
// three axes (u, v, band): N = 2^d cells of u and of v and N distance bands. Band k covers
// r in [R_k, R_{k+1}), R_k = far^(k / (N - 1)) for 0 < k < N, R_0 = 0 (so the lights just outside the
// box, whose rounded r may be <= 1, fall into band 0), and the last band is unbounded: it also holds
// the directional lights (the points at infinity in its directions).
//
// Regions. Every cell is classified (outside_cell_test.hpp) for its region grown by 2^-20 in u, v
// and relatively in r, far above the rounding of cell(): in homogeneous box coordinates (q, w) the
// grown region is the convex hull of its corners, 8 points (w = 1) for a bounded band, and for an
// unbounded band 4 points at its inner distance plus its 4 corner directions (w = 0).
#include <array>
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

namespace sombra {

// Directional lights whose largest |D_a / H_a| is below this, and lights with a coordinate above
// kOutsideMaxCoordinate, are left to brute force: the cell tests bound the float rounding of facing()
// relative to these magnitudes (outside_cell_test.hpp).
inline constexpr double kOutsideMinDirection = 0x1p-40;
inline constexpr double kOutsideMaxCoordinate = 0x1p64;

struct OutsideCell {
  uint32_t face = 0;
  uint64_t node = 0;  // lowest-level node of the face tree
};

// The corners of a grown cell region in homogeneous box coordinates.
struct OutsideRegion {
  std::array<glm::dvec4, 8> corners;
  bool unbounded = false;  // corners 4..7 are directions (w = 0)
};

class OutsideGeometry {
 public:
  OutsideGeometry() = default;
  // depth 0: no hierarchy. far > 1.
  OutsideGeometry(const glm::dvec3& rootMin, const glm::dvec3& rootMax, uint32_t depth, double far);

  uint32_t depth() const { return depth_; }
  double far() const { return far_; }
  const glm::dvec3& rootMin() const { return rootMin_; }
  const glm::dvec3& rootMax() const { return rootMax_; }
  const glm::dvec3& center() const { return center_; }
  const glm::dvec3& half() const { return half_; }
  uint64_t nodeCount() const;  // per face

  // The cell of a point light (w == 1) outside the closed root box or a directional light
  // (w == 0); nullopt for every other light (inside, other w, not finite, out of the magnitudes
  // above) and when depth() == 0.
  std::optional<OutsideCell> cell(const glm::vec4& light) const;

  OutsideRegion region(uint32_t face, uint64_t node) const;

 private:
  uint32_t depth_ = 0;
  double far_ = 0.0;
  glm::dvec3 rootMin_{-1.0}, rootMax_{1.0}, center_{0.0}, half_{1.0};
  std::array<double, 33> radii_{};  // R_0 .. R_N
};

}  // namespace sombra
