#pragma once
// What an HSSV octree is built with (Ch. 7.2, 7.3.1, 7.7.1).
#include <cstdint>
#include <string>

namespace sombra {

enum class OctreeCompression {
  AllSiblings,  // basic variant (Sec. 7.3): an edge moves to the parent only when all 8 children share it
  Bitmask8,     // Fig. 7.6 on every level: an edge shared by >= 2 children is stored once under their mask
};

struct OctreeParameters {
  uint32_t depth = 4;    // deepest level (the root is level 0), 1..kMaxOctreeDepth
  float scale = 1.0f;    // multiplier of the scene AABB around its centre (Sec. 7.2), finite and > 0
  OctreeCompression compression = OctreeCompression::Bitmask8;
  // Optional third pass of Sec. 7.7.1: a partial-mask group with fewer ids than this moves down
  // into the children it covers. 0 turns the pass off.
  uint32_t smallGroupThreshold = 0;
  // The hierarchy for lights outside the root box and directional lights (outside_geometry.hpp):
  // depth of its six face trees, 0..kMaxOutsideDepth (0: none, such lights use brute force), and
  // where its last, unbounded distance band begins, in root half extents from the centre (> 1).
  uint32_t outsideDepth = 0;
  float outsideFar = 16.0f;
};

inline constexpr uint32_t kMaxOctreeDepth = 6;
inline constexpr uint32_t kMaxOutsideDepth = 5;

// Throws std::invalid_argument naming the bad field.
void validate(const OctreeParameters& parameters);

OctreeCompression parseCompression(const std::string& name);  // all-siblings | bitmask8
const char* toString(OctreeCompression compression);

}  // namespace sombra
