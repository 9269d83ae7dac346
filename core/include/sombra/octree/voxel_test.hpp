#pragma once
// Alg. 12 made conservative in float arithmetic: an edge instance is SE or NSE for a box only if
// facing() of each of its slot planes is provably the same for every float light in the closed box.
//
// Error bound. facing() computes s = fl(fl(fl(a x + b y) + c z) + d) with w = 1 (d * 1 is exact).
// For the recursive sum of 4 products, |s - exact| <= gamma_4 * (|a x| + |b y| + |c z| + |d|),
// gamma_4 = 4u / (1 - 4u), u = 2^-24, plus at most 8 * 2^-126 if products or sums underflow (also
// with flush-to-zero). Over the box |x| <= X = max |x| etc., so with
//   B = 6u * (|a| X + |b| Y + |c| Z + |d|) + 2^-120
// every light with exact plane value v, |v| > B, has facing() = sign(v). The exact values over
// the box lie in [v(centre) - r, v(centre) + r], r = |a| hx + |b| hy + |c| hz, evaluated in double;
// their double rounding (< 2^-50 * (|a| X + ... + |d|)) is covered by 6u - gamma_4 > 1.9u.
// A zero plane (unused slot) contributes 0 everywhere; otherwise if v(centre) - r > B the slot
// faces +1 in the whole box, if v(centre) + r < -B it faces -1, and else the instance is PE.
#include <array>
#include <cstdint>

#include "sombra/octree/geometry.hpp"
#include "sombra/octree/instance_planes.hpp"

namespace sombra {

// Classification value of an instance for a box: its multiplicity there (0: NSE, else SE) or
// kPotential (PE: some slot may change facing inside the box).
inline constexpr int8_t kPotential = INT8_MIN;

// Facing of one plane proven constant over the closed box: +1, -1, 0, or kPotential.
int provenFacing(const glm::vec4& plane, const VoxelBox& box);

// The instance's classification for the box.
int8_t classifyInstance(const InstancePlanes& planes, uint32_t instance, const VoxelBox& box);
// The same for the instance whose slot planes are slots[0 .. slotCount).
int8_t classifyInstance(const glm::vec4* slots, uint32_t slotCount, const VoxelBox& box);

// The classification for each of the 8 children (slot order of geometry.hpp) of `parent` of the
// instance whose slot planes are slots[0 .. slotCount), each child box grown by `margin` on every
// side; equal to classifyInstance() on those boxes or more conservative (the bound of the grown
// parent is used for all children).
std::array<int8_t, 8> classifyChildren(const glm::vec4* slots, uint32_t slotCount, const VoxelBox& parent,
                                       double margin);

}  // namespace sombra
