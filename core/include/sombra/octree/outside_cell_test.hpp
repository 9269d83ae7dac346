#pragma once
// The conservative classification of an edge instance for a region of the outside hierarchy
// (outside_geometry.hpp): SE or NSE only if facing() of each of its slot planes is provably the same
// for every float light the region holds, point lights (w = 1) and directional lights (w = 0).
//
// Error bound, as for voxels (voxel_test.hpp): facing() of a light L = (x, w) is sign(v), v the
// exact plane value, whenever |v| > 4.0001u * S(L) + 8 * 2^-126, S(L) = |a x| + |b y| + |c z| + |d w|
// (u = 2^-24), provided nothing overflows: planes with a coefficient >= 2^60 are left PE, and
// lights have coordinates <= kOutsideMaxCoordinate, so every partial sum stays below 2^126.
// In box coordinates (x = C w + H q) the plane value is F(q, w) = sum a_i H_i q_i + (n.C + d) w,
// linear, and S(L) <= P(q, w) = sum |a_i| H_i |q_i| + (sum |a_i C_i| + |d|) |w|, a seminorm. So
// G = F - 6u P is concave and positively homogeneous, hence superadditive, and a region point
// X = sum l_k V_k + sum m_j D_j (corners V_k with w = 1, weights l summing to 1; corner directions
// D_j with w = 0, m_j >= 0) has G(X) >= min_k G(V_k) when every G(D_j) >= 0. A slot faces +1 in the
// region if G(V_k) > 2^-120 at every point corner and G(D_j) > 2^-120 / kOutsideMinDirection at every
// direction corner: a directional light r * (sum l_j D_j) with r >= kOutsideMinDirection then has
// G > 2^-120 too. -1 likewise with F + 6u P. The corners are evaluated in double, whose rounding
// (< 2^-49 P) is covered by 6u - 4.0001u.
#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "sombra/octree/outside_geometry.hpp"
#include "sombra/octree/voxel_test.hpp"

namespace sombra {

// Facing of one plane proven constant over the region: +1, -1, 0 (zero plane), or kPotential.
int provenFacing(const glm::vec4& plane, const OutsideGeometry& geometry, const OutsideRegion& region);

// The multiplicity of the instance with slot planes slots[0 .. slotCount) in the region (0: NSE,
// else SE), or kPotential.
int8_t classifyInstance(const glm::vec4* slots, uint32_t slotCount, const OutsideGeometry& geometry,
                        const OutsideRegion& region);

}  // namespace sombra
